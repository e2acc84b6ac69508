# Engine tests: device, G-buffer pass against ray casting and the CPU BRDF, image I/O, real scenes, the stereo rig.
luster_add_test(engine_tests
  SOURCES test_device.cpp test_gbuffer.cpp test_image_io.cpp test_scenes.cpp test_stereo_rig.cpp
  LIBS luster_engine luster_gbuffer luster_image_io luster_test_support
  LABELS engine)

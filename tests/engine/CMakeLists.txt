# Engine tests: device, G-buffer pass against ray casting and the CPU BRDF, image I/O, real scenes,
# the stereo rig, the two-view-render baseline against the physical two-view reference, the
# benchmark peers against their CPU reference, and the materials and generated lights/framing of
# loaded glTF scenes, transparency drawn per eye after the passes, and the B10G11R11 layer format.
# tinyexr: test_exr_check writes EXRs in each compression (the engine's writer uses ZIP only).
find_package(tinyexr CONFIG REQUIRED)
luster_add_test(engine_tests
  SOURCES test_device.cpp test_gbuffer.cpp test_gbuffer_instances.cpp gbuffer_test_scene.cpp test_image_io.cpp
          test_scenes.cpp test_stereo_rig.cpp
          test_two_view_render.cpp test_peers.cpp test_peer_methods.cpp test_guard_band_renderer.cpp test_layer_format.cpp
          test_gbuffer_materials.cpp
          test_auto_rig.cpp test_transparency.cpp test_environment.cpp test_environment_files.cpp
          test_environment_hdr.cpp test_exr_check.cpp
  LIBS luster_engine luster_gbuffer luster_image_io luster_image_checks luster_stereo luster_metrics luster_test_support
       ${LUSTER_STB_LIB} tinyexr::tinyexr
  LABELS engine)

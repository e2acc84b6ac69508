# Engine shaders: the cyclopean G-buffer pass. Embedded as SPIR-V headers (luster_engine_shaders).
luster_embed_shaders(TARGET luster_engine_shaders
  SOURCES gbuffer.vert gbuffer.frag
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine_shared.h)

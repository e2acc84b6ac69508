# Engine shaders: the cyclopean G-buffer pass. Embedded as SPIR-V headers (luster_engine_shaders).
luster_embed_shaders(TARGET luster_engine_shaders
  SOURCES gbuffer.vert gbuffer.frag background.vert background.frag environment.comp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine_shared.h ${LUSTER_SHADER_HEADERS})

# The benchmark's peers (engine/stereo/peer_reproject.cpp): luster_peer_shaders.
luster_embed_shaders(TARGET luster_peer_shaders
  SOURCES peer_range.comp peer_reproject.comp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine_shared.h ${CMAKE_CURRENT_SOURCE_DIR}/peer_core.glsl
          ${LUSTER_SHADER_HEADERS})

# The interactive viewer's display pass (engine/window/present_pass.cpp): luster_window_shaders.
luster_embed_shaders(TARGET luster_window_shaders
  SOURCES present.vert present.frag
  DEPENDS ${PROJECT_SOURCE_DIR}/shaders/luster_shared.h)

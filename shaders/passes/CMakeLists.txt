luster_embed_shaders(TARGET luster_pass_shaders
  SOURCES prepare.comp warpmap.comp tiles.comp reproject.comp
  DEPENDS ${LUSTER_SHADER_HEADERS}
          ${CMAKE_CURRENT_SOURCE_DIR}/core/common.glsl
          ${CMAKE_CURRENT_SOURCE_DIR}/core/weights.glsl
          ${CMAKE_CURRENT_SOURCE_DIR}/core/dibr.glsl
          ${CMAKE_CURRENT_SOURCE_DIR}/core/present.glsl)

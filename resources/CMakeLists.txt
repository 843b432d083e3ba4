# Resource files compiled into the core, so the programs run with no files beside them.
set(_embed_out ${CMAKE_CURRENT_BINARY_DIR}/embedded_iiwa7_yaml.cpp)
add_custom_command(
  OUTPUT ${_embed_out}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/robots/iiwa7.yaml -DOUT=${_embed_out}
          -DNAME=builtin_iiwa7_yaml -DNS=capek::resources -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/iiwa7.yaml ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding robots/iiwa7.yaml")
add_library(capek_resources STATIC ${_embed_out})
target_include_directories(capek_resources PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(CAPEK_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} PARENT_SCOPE)

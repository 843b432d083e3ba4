# Turns a text file into a C++ source defining `std::string_view NAME()`, so a resource
# file is compiled in verbatim and stays the one source of truth for its numbers.
# Usage: cmake -DIN=file -DOUT=file.cpp -DNAME=fn -DNS=namespace -P EmbedText.cmake
file(READ "${IN}" content)
string(FIND "${content}" ")capek_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter")
endif()
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by cmake/EmbedText.cmake. Do not edit.\n#include <string_view>\nnamespace ${NS} {\nstd::string_view ${NAME}() {\n  static constexpr char text[] = R\"capek_embed(${content})capek_embed\";\n  return {text, sizeof(text) - 1};\n}\n}  // namespace ${NS}\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")

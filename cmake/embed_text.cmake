# Writes OUTPUT, a C++ file defining `std::string_view forage::FUNCTION()` that returns the
# text of INPUT, so that the binary carries its defaults wherever it runs.
file(READ ${INPUT} text)
set(delimiter "FORAGE_TEXT")
string(FIND "${text}" ")${delimiter}" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter ${delimiter}")
endif()
file(WRITE ${OUTPUT}.tmp
"// Generated from ${SOURCE_NAME} by cmake/embed_text.cmake.\n"
"#include <string_view>\n"
"namespace forage {\n"
"std::string_view ${FUNCTION}() {\n"
"  return R\"${delimiter}(${text})${delimiter}\";\n"
"}\n"
"}  // namespace forage\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)

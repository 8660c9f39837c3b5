# Writes OUTPUT, a C++ file defining forage::default_description_text() from INPUT.
file(READ ${INPUT} text)
set(delimiter "FORAGE_DESC")
string(FIND "${text}" ")${delimiter}" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter ${delimiter}")
endif()
file(WRITE ${OUTPUT}.tmp
"// Generated from descriptions/sims-walker.desc by cmake/embed_description.cmake.\n"
"#include <string_view>\n"
"namespace forage {\n"
"std::string_view default_description_text() {\n"
"  return R\"${delimiter}(${text})${delimiter}\";\n"
"}\n"
"}  // namespace forage\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)

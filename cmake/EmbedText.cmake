# cmake -DINPUT=file -DOUTPUT=file.cpp -DSYMBOL=name -P EmbedText.cmake
# Writes a C++ source defining `std::string_view SYMBOL()` with INPUT's text.
file(READ "${INPUT}" text)
string(FIND "${text}" ")embed\"" clash)
if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${INPUT} contains the raw-string terminator )embed\"")
endif()
file(WRITE "${OUTPUT}.tmp"
     "// Generated from ${INPUT} by cmake/EmbedText.cmake. Do not edit.\n"
     "#include <string_view>\n"
     "namespace skel {\n"
     "std::string_view ${SYMBOL}() {\n"
     "    static constexpr char kText[] = R\"embed(${text})embed\";\n"
     "    return std::string_view(kText, sizeof kText - 1);\n"
     "}\n"
     "}  // namespace skel\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")

# Turns gl/shaders/*.glsl (listed in SHADERS) into a C++ source with one string per file, so the
# executables need no shader files at run time; a shader #includes another by its file name
# (gl/src/shader.cpp expands it), core/include/sf/colour/composite_math.h among them. Invoked by
# gl/sources.cmake at build time.
set(out "// Generated from gl/shaders by gl/embed_shaders.cmake. Do not edit.\n")
string(APPEND out "#include <map>\n#include <string>\nnamespace sf::gl {\n")
string(APPEND out "const std::map<std::string, std::string>& embeddedShaders() {\n")
string(APPEND out "  static const std::map<std::string, std::string> m = {\n")
string(REPLACE "|" ";" SHADERS "${SHADERS}")
foreach(f ${SHADERS})
  get_filename_component(name ${f} NAME)
  file(READ ${f} body)
  string(APPEND out "    {\"${name}\", R\"sfglsl(${body})sfglsl\"},\n")
endforeach()
string(APPEND out "  };\n  return m;\n}\n}  // namespace sf::gl\n")
file(WRITE ${OUTPUT}.tmp "${out}")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)

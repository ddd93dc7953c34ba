# Warnings live in an INTERFACE target that every project target links PRIVATE.
add_library(sf_warnings INTERFACE)
target_compile_options(sf_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wimplicit-fallthrough
  # GCC 12 false positives in libstdc++ string concatenation (GCC bug 105329/105651).
  -Wno-restrict)
if(SF_WARNINGS_AS_ERRORS)
  target_compile_options(sf_warnings INTERFACE -Werror)
endif()
add_library(sf::warnings ALIAS sf_warnings)

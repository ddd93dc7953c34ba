# Sanitizer builds.
#   SF_SANITIZE=ON  ASan + UBSan over every target (gcc or clang): `make test-sanitize` builds the
#                   whole project and its tests so in build-asan/ and runs ctest
#                   (scripts/test-sanitize.sh; suppressions in tests/sanitizer/).
#   SF_FUZZ=ON      libFuzzer harnesses over sf::core (clang only; `make fuzz`, build-fuzz/,
#                   fuzz/CMakeLists.txt sets the instrumentation on sf_core and the harnesses).
option(SF_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SF_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; sf::core only, no GL or apps)" OFF)

if(SF_SANITIZE AND SF_FUZZ)
  message(FATAL_ERROR "SF_SANITIZE and SF_FUZZ are separate builds (build-asan/, build-fuzz/)")
endif()

if(SF_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding fails the test instead of scrolling past.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

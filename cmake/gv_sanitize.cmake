# GV_SANITIZE: the whole project with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test
# --sanitize builds it in build-sanitize/). Undefined behaviour aborts like a memory error does, so a
# finding fails its test instead of scrolling past in a log.
# GV_FUZZ (clang only, scripts/fuzz builds it in build-fuzz/): every library instrumented for libFuzzer's
# coverage, and the targets in tests/fuzz/ linked with libFuzzer's main instead of the replay main.
option(GV_SANITIZE "build with ASan + UBSan" OFF)
option(GV_FUZZ "build the libFuzzer targets (clang)" OFF)
if(GV_SANITIZE OR GV_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GV_FUZZ needs clang++ (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

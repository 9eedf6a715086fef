# Where a test lives:
#   tests/libshared/, tests/formats/   unit tests of those folders, a file per module
#   tests/STAGE/                       unit tests of tools/gv-STAGE's library (tests/remesh/ for gv-remesh)
#   tests/gv-NAME/CASE/                golden cases of tools/gv-NAME (cmd, ref/), registered by gv_add_tool
#   tests/testgen/                     gv-testgen, which makes the golden cases' inputs, a file per kind
#   tests/character/, reconstruction/  across stages, on synthetic and real captures
#   tests/cluster/                     the character built on a one-node Slurm cluster
#   tests/golden/                      the golden runner and its tolerances
# Benchmark programs live in bench/, run by scripts/bench*.
add_subdirectory(testgen)
file(GLOB gv_unit_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${gv_unit_dirs})
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(n ${d} NAME)
  if(NOT n STREQUAL "testgen")
    add_subdirectory(${d})
  endif()
endforeach()

# Every program the tests and scripts call is built or installed by scripts/setup; and the check itself
# notices a program that is not (a case calling one that no package here provides).
add_test(NAME check-commands COMMAND ${PROJECT_SOURCE_DIR}/tests/check-commands ${PROJECT_SOURCE_DIR}
  ${PROJECT_BINARY_DIR}/bin)
add_test(NAME check-commands/notices-a-missing-program COMMAND bash -c [=[
  set -eu; tree=$(mktemp -d); trap 'rm -rf "$tree"' EXIT
  mkdir -p "$tree/scripts" "$tree/tests/gv-x/case" "$tree/tests/golden"
  cp "$0/tests/check-commands" "$0/tests/command-words.awk" "$tree/tests/"
  printf 'packages=(\n  coreutils\n)\n' > "$tree/scripts/setup"; touch "$tree/tests/golden/lib.sh"
  printf 'sort in | no-such-program-gv --x\n' > "$tree/tests/gv-x/case/cmd"
  if out=$("$tree/tests/check-commands" "$tree" "$1"); then echo "passed: $out"; exit 1; fi
  echo "$out"; [ "$out" = "tests/gv-x/case/cmd: calls no-such-program-gv, which is neither built nor installed here" ]
  ]=] ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin)

#include "libshared/error.h"

#include <gtest/gtest.h>

// A reason quotes what a file says; a newline or an escape there must not break the one-line rule.
TEST(Error, ControlCharactersOfAFileDoNotBreakTheLine) {
  const gv::Error e("a.exr", "layout \"oct\nahedral\x1b[31m\", not octahedral");
  EXPECT_STREQ(e.what(), "a.exr: layout \"oct?ahedral?[31m\", not octahedral");
  EXPECT_EQ(e.reason(), "layout \"oct?ahedral?[31m\", not octahedral");
  EXPECT_EQ(e.file(), "a.exr");
  // Letters beyond ASCII are text, not control characters.
  EXPECT_STREQ(gv::Error("", "3×3 matrix").what(), "3×3 matrix");
}

// The one sniffer: each format's magic, an AVI told from another RIFF file, extensions in any case, and
// the note a refusal adds.
#include "formats/file_kind.h"

#include <gtest/gtest.h>

namespace gv {
namespace {

using namespace std::string_view_literals;

TEST(FileKind, MagicNumbers) {
  EXPECT_EQ(file_kind("ply\nformat binary_little_endian 1.0\n"), FileKind::mesh);
  EXPECT_EQ(file_kind("ply\r\nformat ascii 1.0\r\n"), FileKind::mesh);
  EXPECT_EQ(file_kind("plywood"), FileKind::unknown);
  EXPECT_EQ(file_kind("\x20\x42\x44\x56\0\0\0\0\xdc\0\0\0"sv), FileKind::volume);
  EXPECT_EQ(file_kind("\x20\x42\x44\x56\1\0\0\0"sv), FileKind::unknown);
  EXPECT_EQ(file_kind("\x76\x2f\x31\x01\x02\0\0\0"sv), FileKind::geometry_image);
  EXPECT_EQ(file_kind("RIFF\x10\0\0\0AVI LIST"sv), FileKind::geometry_video);
  EXPECT_EQ(file_kind("RIFF\x10\0\0\0WAVEfmt "sv), FileKind::riff);
  EXPECT_EQ(file_kind("RIFF"), FileKind::riff);
  EXPECT_EQ(file_kind("%YAML:1.0\n"), FileKind::rig);
  EXPECT_EQ(file_kind("\x89PNG\r\n\x1a\n"), FileKind::png);
  EXPECT_EQ(file_kind(""), FileKind::unknown);
  EXPECT_EQ(file_kind("{\"gv\": \"motion-graph\"}"), FileKind::unknown); // JSON has no magic
}

TEST(FileKind, Extensions) {
  EXPECT_EQ(file_kind_of_name("a/b.PLY"), FileKind::mesh);
  EXPECT_EQ(file_kind_of_name("b.obj"), FileKind::mesh);
  EXPECT_EQ(file_kind_of_name("b.Off"), FileKind::mesh);
  EXPECT_EQ(file_kind_of_name("cameras.yml"), FileKind::rig);
  EXPECT_EQ(file_kind_of_name("graph.json"), FileKind::motion_graph);
  EXPECT_EQ(file_kind_of_name("hull.vdb"), FileKind::volume);
  EXPECT_EQ(file_kind_of_name("f.exr"), FileKind::geometry_image);
  EXPECT_EQ(file_kind_of_name("clip.AVI"), FileKind::geometry_video);
  EXPECT_EQ(file_kind_of_name("mask.png"), FileKind::unknown);
  EXPECT_EQ(file_kind_of_name("README"), FileKind::unknown);
}

TEST(FileKind, NotesForRefusals) {
  EXPECT_EQ(file_kind_note("\x89PNG\r\n"), " (it is a PNG image)");
  EXPECT_EQ(file_kind_note("\x76\x2f\x31\x01"), " (it is an OpenEXR image)");
  EXPECT_EQ(file_kind_note("RIFF"), " (it is a RIFF/AVI file)");
  EXPECT_EQ(file_kind_note("RIFF\0\0\0\0AVI "sv), " (it is a RIFF/AVI file)");
  EXPECT_EQ(file_kind_note("\x20\x42\x44\x56\0\0\0\0"sv), " (it is an OpenVDB volume)");
  EXPECT_EQ(file_kind_note("ply\n"), " (it is a PLY file)");
  EXPECT_EQ(file_kind_note("%YAML:1.0"), " (it is a YAML file)");
  EXPECT_EQ(file_kind_note("hello"), "");
}

} // namespace
} // namespace gv

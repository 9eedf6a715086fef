// gv-export: a geometry video, or a motion graph's clips, as binary glTF 2.0 (.glb).
#include "tools/gv-export/export.h"

#include "libshared/cli.h"
#include "libshared/context.h"

int main(int argc, char** argv) {
  gv::Cli cli("gv-export", "Write a geometry video (CLIP.avi) or a motion graph's clips (GRAPH.json) as binary glTF (.glb)");
  CLI::App& app = cli.app();
  gv::ExportOptions o;
  app.add_option("INPUT", o.input, "A geometry video (CLIP.avi) or a motion graph (GRAPH.json)")->required();
  app.add_option("-o,--output", o.output, "The glTF file to write (OUT.glb)")->required();
  app.add_option("--size", o.size, "Write the level of detail of this size (257, 129 or 65 of a 257² clip)")
      ->check(gv::positive);
  return cli.run(argc, argv, [&] {
    gv::ExportSummary s = gv::export_glb(o);
    gv::note(o.output + ": " + std::to_string(s.clips) + " clips, " + std::to_string(s.frames) + " frames, " +
             std::to_string(s.bytes) + " bytes");
    return 0;
  });
}

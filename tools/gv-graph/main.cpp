// gv-graph: the motion graph of a character found in its geometry videos (heel strikes, root motion,
// cycles, transitions), written as the JSON gv-play reads.
#include "libshared/cli.h"
#include "libshared/error.h"
#include "tools/gv-graph/graph.h"

int main(int argc, char** argv) {
  gv::Cli cli("gv-graph", "Build the motion graph of a character from its geometry videos alone");
  gv::graph::GraphOptions o;
  CLI::App& app = cli.app();
  app.add_option("CLIP", o.inputs, "Geometry videos (CLIP.avi), or folders of them; A-B.avi joins A and B")
      ->required();
  app.add_option("-o,--output", o.output, "The motion graph to write (graph.json)")->required();
  app.add_option("--rig", o.rig, "cameras.yaml whose up axis and floor the clips stand on (default: z up, floor 0)");
  app.add_option("--one-shot", o.one_shot, "Clips that are one-shot moves, not cycles (comma-separated)")
      ->delimiter(',');
  app.add_option("--max-distance", o.max_distance, "Farthest shape-and-motion distance a join or a loop may have")
      ->capture_default_str();
  app.add_option("--min-cycle", o.min_cycle, "Shortest cycle, seconds")->capture_default_str();
  app.add_option("--window", o.window, "Frames either side compared at a join or a loop")->capture_default_str();
  return cli.run(argc, argv, [&] {
    gv::MotionGraph graph = gv::graph::build_motion_graph(o);
    gv::write_motion_graph(graph, o.output);
    gv::note(o.output + ": " + std::to_string(graph.clips.size()) + " clips, " +
             std::to_string(graph.transitions.size()) + " transitions");
    return 0;
  });
}

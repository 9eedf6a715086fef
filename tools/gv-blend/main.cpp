// gv-blend: the seamless cycles and blended transitions of a motion graph (Starck et al. Sec. 5), each
// join made of matched geometry images mixed over a few frames, written as a graph the player plays.
#include "formats/motion_graph.h"
#include "libshared/cli.h"
#include "libshared/error.h"
#include "tools/gv-blend/blend.h"

#include <map>

int main(int argc, char** argv) {
  gv::Cli cli("gv-blend", "Blend a motion graph's cycles and transitions from matched geometry images (Starck et al. Sec. 5)");
  gv::blend::BlendOptions o;
  CLI::App& app = cli.app();
  app.add_option("GRAPH", o.input, "The motion graph found by gv-graph (graph.json)")->required();
  app.add_option("-o,--output", o.output, "The blended graph to write; its videos go to the folder named after it")->required();
  app.add_option("--rig", o.rig, "cameras.yaml whose up axis and floor the clips stand on (default: z up, floor 0)");
  app.add_option("--blend-frames", o.blend_frames,
                 "Frames blended at each join (the paper's 5), or auto: per join, as many as its hard cut needs")
      ->transform(CLI::Transformer(std::map<std::string, std::string>{{"auto", "0"}}))
      ->check(CLI::Range(0, 50))->capture_default_str();
  const std::map<std::string, gv::blend::Method> methods{
      {"match", gv::blend::Method::match}, {"pixel", gv::blend::Method::pixel}, {"cut", gv::blend::Method::cut}};
  app.add_option("--method", o.method,
                 "match: blend matched frames (the paper); pixel: blend pixel by pixel, unmatched; cut: no blend")
      ->transform(CLI::CheckedTransformer(methods))->capture_default_str();
  const std::map<std::string, gv::blend::Ease> eases{{"linear", gv::blend::Ease::linear}, {"smooth", gv::blend::Ease::smooth}};
  app.add_option("--ease", o.ease, "The blend's weights over its frames: linear (the paper) or smooth (smoothstep)")
      ->transform(CLI::CheckedTransformer(eases))->capture_default_str();
  return cli.run(argc, argv, [&] {
    const gv::MotionGraph graph = gv::blend::blend_graph(o);
    gv::note(o.output + ": " + std::to_string(graph.clips.size()) + " clips, " + std::to_string(graph.transitions.size()) +
             " transitions blended");
    return 0;
  });
}

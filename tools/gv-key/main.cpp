// gv-key: masks of the person in blue- or green-screen images, one image or every camera of a capture
// frame.
#include "libshared/cli.h"
#include "libshared/error.h"
#include "tools/gv-key/key_files.h"

#include <filesystem>
#include <optional>

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string input, output, motion, plate;
  std::optional<int> frame;
  gv::key::KeyOptions key;
  bool no_refine = false;
};

int key_image(const Options& o) {
  if (o.output.empty()) throw gv::UsageError("-o MASK is required when INPUT is an image");
  if (!o.motion.empty() || o.frame) throw gv::UsageError("--motion and --frame are for a capture folder");
  gv::key::key_image_file(o.input, o.output, o.plate, o.key);
  return 0;
}

int key_capture(const Options& o) {
  if (o.motion.empty() || !o.frame) throw gv::UsageError("a capture folder needs --motion and --frame");
  if (!o.output.empty()) throw gv::UsageError("-o is for one image; a capture's masks go to MOTION/mask/");
  gv::key::key_capture_frame(o.input, o.motion, *o.frame, o.plate, o.key);
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  gv::Cli cli("gv-key", "Chroma-key the person out of blue- or green-screen images.");
  Options o;
  auto& app = cli.app();
  auto& k = o.key;
  app.add_option("INPUT", o.input, "An image, or a capture folder (with --motion and --frame)")->required();
  app.add_option("-o,--output", o.output, "Mask to write (one image)");
  app.add_option("--motion", o.motion, "Motion of the capture to key");
  app.add_option("--frame", o.frame, "Frame of the capture to key");
  app.add_option("--plate", o.plate, "Clean plate: an image, or for a capture the motion whose frame 0 is the empty studio");
  app.add_option("--screen", k.screen, "Backdrop colour: blue, green or auto")
      ->check(CLI::IsMember({"auto", "blue", "green"}))
      ->capture_default_str();
  app.add_option("--border", k.border, "Width of the border that shows the backdrop, fraction of the image")
      ->check(CLI::Range(0.005, 0.25))
      ->capture_default_str();
  app.add_option("--threshold", k.threshold, "Chroma distance from the backdrop, in its standard deviations, beyond which a pixel is person")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
  app.add_option("--shadow", k.shadow, "Darkest fraction of the backdrop's brightness still taken for backdrop")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--dark", k.dark, "Brightness (0..1) below which a pixel belongs to a dark wall, if the border shows one")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--open", k.open, "Radius in pixels of the opening that removes specks")->check(CLI::Range(0, 50))->capture_default_str();
  app.add_option("--close", k.close, "Radius in pixels of the closing that fills cracks")->check(CLI::Range(0, 50))->capture_default_str();
  app.add_option("--holes", k.holes, "Holes smaller than this fraction of the image are filled")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--grabcut", k.iterations, "GrabCut rounds in a band around the keyed person (0: none)")
      ->check(CLI::Range(0, 20))
      ->capture_default_str();
  app.add_option("--band", k.band, "Width of that band, as a fraction of the person's height")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--dark-reach", k.dark_reach, "Dark pixels this far into the band (fraction of its width) start as probable person")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--support", k.support,
                 "Mean log-likelihood ratio, person to backdrop, in nats a pixel, that a region GrabCut adds must reach")
      ->check(CLI::Range(-20.0, 20.0))
      ->capture_default_str();
  app.add_option("--core", k.core, "Depth in pixels beyond which the keyed person is sure person for GrabCut")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  app.add_option("--gamma", k.gamma, "Tone curve under which GrabCut compares colours (below 1 lifts the shadows)")
      ->check(CLI::Range(0.1, 3.0))
      ->capture_default_str();
  app.add_option("--pixels", k.pixels, "GrabCut windows larger than this many pixels are cut at a reduced scale")
      ->check(CLI::Range(1e3, 1e8))
      ->capture_default_str();
  app.add_option("--grow", k.grow, "Radius in pixels by which the final mask is dilated")->check(CLI::Range(0, 50))->capture_default_str();
  app.add_flag("--no-refine", o.no_refine, "Skip the half-coverage estimate along the outline");
  return cli.run(argc, argv, [&] {
    o.key.refine = !o.no_refine;
    std::error_code ec;
    return fs::is_directory(o.input, ec) ? key_capture(o) : key_image(o);
  });
}

// gv-video: geometry images (EXR) to a geometry video (AVI, FFV1) and back.
#include "tools/gv-video/clip.h"

#include "libshared/cli.h"

int main(int argc, char** argv) {
  gv::Cli cli("gv-video", "Encode geometry images (EXR) as a geometry video (AVI, FFV1), or decode one");
  CLI::App& app = cli.app();
  app.require_subcommand(1);
  app.fallthrough(); // -v, --threads, --stats may follow the subcommand

  gv::EncodeOptions encode;
  CLI::App* enc = app.add_subcommand("encode", "FRAME.exr... to one AVI geometry video");
  enc->add_option("FRAME", encode.frames, "Geometry images of one size, in order")->required();
  enc->add_option("-o,--output", encode.output, "The geometry video to write (CLIP.avi)")->required();
  enc->add_option("--fps", encode.fps, "Frame rate")->capture_default_str()->check(CLI::Range(0.001, 1000.0));
  enc->add_flag("--paper", encode.paper, "The paper's 24 bit/pixel: 8 bits per axis at a fixed 1 cm step");

  gv::DecodeOptions decode;
  CLI::App* dec = app.add_subcommand("decode", "One AVI geometry video to EXR geometry images");
  dec->add_option("CLIP", decode.input, "The geometry video (CLIP.avi)")->required();
  dec->add_option("-o,--output", decode.pattern, "Frame path pattern with one %d, e.g. DIR/%04d.exr")->required();
  dec->add_option("--start-number", decode.start_number, "Number of the first frame")->capture_default_str();

  return cli.run(argc, argv, [&] {
    if (*enc) {
      gv::encode_clip(encode);
    } else {
      gv::check_frame_pattern(decode.pattern);
      int frames = gv::decode_clip(decode);
      gv::note(decode.input + ": " + std::to_string(frames) + " frames decoded");
    }
    return 0;
  });
}

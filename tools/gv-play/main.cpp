// gv-play: the real-time free-viewpoint player of a motion graph or a geometry video.
#include "tools/gv-play/player.h"

#include "libshared/cli.h"
#include "libshared/error.h"

int main(int argc, char** argv) {
  gv::Cli cli("gv-play", "Play a motion graph (GRAPH.json) or a geometry video (CLIP.avi) in real time, "
                         "from any viewpoint");
  CLI::App& app = cli.app();
  gv::PlayOptions o;
  app.add_option("INPUT", o.input, "The motion graph (GRAPH.json) or one geometry video (CLIP.avi)")
      ->required();
  app.add_option("--script", o.script, "Control by frame number: \"0:idle 50:walk 80:turn=30 120:jog\"");
  app.add_option("--frames", o.frames, "Render this many frames headless, then stop")->check(CLI::Range(1, 1000000));
  app.add_option("--record", o.record, "Write what is shown as a lossless video (OUT.avi, FFV1)");
  app.add_option("--screenshot", o.screenshot, "Write frames as PNG: DIR/%04d.png for each, OUT.png for the last");
  app.add_option("--camera", o.camera, "Render exactly through a capture camera: CAMERAS.yaml:NAME");
  app.add_option("--rig", o.rig, "Cameras for the c key (CAMERAS.yaml); --camera's rig by default");
  app.add_option("--bench", o.bench, "Render this many frames with vsync off and print frames per second")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--lod", o.lod, "Level of detail: auto (by screen size), or 0, 1, 2 for 257², 129², 65²")
      ->capture_default_str();
  app.add_option("--width", o.width, "Window width in pixels (--camera: the camera's)")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  app.add_option("--height", o.height, "Window height in pixels (--camera: the camera's)")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  app.add_option("--distance", o.distance, "Start the orbit camera this many metres from the character "
                                           "(default: 2.2 times its size, at least 2)")
      ->check(CLI::Range(0.5, 50.0));
  app.add_option("--speed", o.speed, "Playback speed of a single video")->capture_default_str()->check(
      CLI::Range(1.0 / 16, 16.0));
  bool no_status = false, no_floor = false;
  app.add_flag("--no-status", no_status, "Hide the on-screen status line");
  app.add_flag("--no-floor", no_floor, "Draw the character alone, without the floor");
  app.add_option("--trace", o.trace, "Write one line per frame shown (index, state, frame, root x y heading) "
                                     "to FILE or - for stdout");
  app.add_flag("--dry-run", o.dry_run, "Run the control for --frames frames without OpenGL (with --trace)");

  return cli.run(argc, argv, [&] {
    o.status = !no_status;
    o.floor = !no_floor;
    if (o.dry_run && o.frames == 0 && o.script.empty()) throw gv::UsageError("--dry-run needs --frames or --script");
    if (o.bench > 0 && (!o.record.empty() || !o.screenshot.empty()))
      throw gv::UsageError("--bench measures rendering alone: leave out --record and --screenshot");
    return gv::play(o);
  });
}

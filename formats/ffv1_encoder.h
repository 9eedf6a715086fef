#pragma once
// The one place gv starts an FFV1 encoder (lossless video): the geometry video's two streams and
// gv-play's --record each pass their own settings, and get the same bytes as before they shared it.
//
//   Ffv1Settings s{width, height, AV_PIX_FMT_BGR0, av_d2q(fps, 100000)};
//   AVCodecContext* c = open_ffv1_encoder(s, path);   // the caller frees it with avcodec_free_context
extern "C" {
#include <libavcodec/avcodec.h>
}

#include <string>

namespace gv {

struct Ffv1Settings {
  int width = 0, height = 0;
  AVPixelFormat pixel_format = AV_PIX_FMT_NONE;
  AVRational rate{0, 1};      // frames a second; the time base is its inverse
  bool global_header = false; // the container keeps the codec's header (AVI's extradata)
  bool bitexact = false;      // no encoder-dependent bytes
  // FFV1 version (libavcodec's level); 3 gives slices and per-slice CRCs. Negative: libavcodec's default.
  int level = -1;
  int slices = 0;           // 0: libavcodec's choice; a fixed count keeps the bytes free of the thread count
  bool slice_crc = false;   // CRC per slice, so that damage is detected on decode
  int threads = 1;          // slice threads
};

// Throws gv::Error(path, reason) when libavcodec has no FFV1 encoder or refuses the settings.
AVCodecContext* open_ffv1_encoder(const Ffv1Settings& settings, const std::string& path);

} // namespace gv

#include "formats/ffv1_encoder.h"

#include "libshared/error.h"

extern "C" {
#include <libavutil/opt.h>
}

namespace gv {

AVCodecContext* open_ffv1_encoder(const Ffv1Settings& settings, const std::string& path) {
  const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_FFV1);
  if (!codec) throw Error(path, "this libavcodec has no FFV1 encoder");
  AVCodecContext* c = avcodec_alloc_context3(codec);
  if (!c) throw Error(path, "out of memory");
  c->width = settings.width;
  c->height = settings.height;
  c->pix_fmt = settings.pixel_format;
  c->time_base = av_inv_q(settings.rate);
  c->framerate = settings.rate;
  if (settings.bitexact) c->flags |= AV_CODEC_FLAG_BITEXACT;
  if (settings.global_header) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (settings.level >= 0) c->level = settings.level;
  c->slices = settings.slices;
  c->thread_type = FF_THREAD_SLICE;
  c->thread_count = settings.threads;
  if (settings.slice_crc) av_opt_set_int(c->priv_data, "slicecrc", 1, 0);
  if (int e = avcodec_open2(c, codec, nullptr); e < 0) {
    avcodec_free_context(&c);
    char message[AV_ERROR_MAX_STRING_SIZE] = {0};
    av_strerror(e, message, sizeof message);
    throw Error(path, std::string("cannot start the FFV1 encoder: ") + message);
  }
  return c;
}

} // namespace gv

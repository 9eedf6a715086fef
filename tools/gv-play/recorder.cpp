#include "tools/gv-play/recorder.h"

#include "formats/ffv1_encoder.h"

#include "libshared/atomic_output.h"
#include "libshared/error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <cmath>

namespace gv {

struct Recorder::State {
  std::string path;
  AtomicOutput output;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  std::int64_t next = 0;
  bool header_written = false;

  explicit State(const std::string& p) : path(p), output(p) {}
  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
  void check(int status, const char* what) const {
    if (status < 0) {
      char message[AV_ERROR_MAX_STRING_SIZE] = {0};
      av_strerror(status, message, sizeof message);
      throw Error(path, std::string(what) + ": " + message);
    }
  }
  void drain(AVFrame* f) {
    check(avcodec_send_frame(codec, f), "cannot encode");
    for (;;) {
      int status = avcodec_receive_packet(codec, packet);
      if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
      check(status, "cannot encode");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "cannot write");
    }
  }
};

Recorder::Recorder(const std::string& path, int width, int height, double fps)
    : state_(std::make_unique<State>(path)) {
  State& s = *state_;
  std::string temp = s.output.temp_path().string();
  s.check(avformat_alloc_output_context2(&s.format, nullptr, "avi", temp.c_str()), "cannot make an AVI");
  s.stream = avformat_new_stream(s.format, nullptr);
  Ffv1Settings settings;
  settings.width = width;
  settings.height = height;
  settings.pixel_format = AV_PIX_FMT_BGR0;
  settings.rate = av_d2q(fps, 100000);
  settings.global_header = (s.format->oformat->flags & AVFMT_GLOBALHEADER) != 0;
  settings.threads = 1; // the same bytes whatever the machine
  s.codec = open_ffv1_encoder(settings, path);
  s.check(avcodec_parameters_from_context(s.stream->codecpar, s.codec), "cannot set the stream");
  s.stream->time_base = s.codec->time_base;
  s.format->flags |= AVFMT_FLAG_BITEXACT;
  s.check(avio_open(&s.format->pb, temp.c_str(), AVIO_FLAG_WRITE), "cannot write");
  s.check(avformat_write_header(s.format, nullptr), "cannot write the header");
  s.header_written = true;
  s.frame = av_frame_alloc();
  s.frame->format = AV_PIX_FMT_BGR0;
  s.frame->width = width;
  s.frame->height = height;
  s.check(av_frame_get_buffer(s.frame, 0), "out of memory");
  s.packet = av_packet_alloc();
}

Recorder::~Recorder() = default;

void Recorder::add(const std::vector<std::uint8_t>& rgb) {
  State& s = *state_;
  s.check(av_frame_make_writable(s.frame), "out of memory");
  for (int y = 0; y < s.frame->height; ++y) {
    std::uint8_t* out = s.frame->data[0] + static_cast<std::ptrdiff_t>(y) * s.frame->linesize[0];
    const std::uint8_t* in = rgb.data() + static_cast<std::size_t>(y) * s.frame->width * 3;
    for (int x = 0; x < s.frame->width; ++x) {
      out[4 * x + 0] = in[3 * x + 2];
      out[4 * x + 1] = in[3 * x + 1];
      out[4 * x + 2] = in[3 * x + 0];
      out[4 * x + 3] = 0;
    }
  }
  s.frame->pts = s.next++;
  s.drain(s.frame);
}

void Recorder::finish() {
  State& s = *state_;
  s.drain(nullptr);
  s.check(av_write_trailer(s.format), "cannot finish");
  avio_closep(&s.format->pb);
  s.output.commit();
}

} // namespace gv

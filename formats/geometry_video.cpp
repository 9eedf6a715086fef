#include "formats/geometry_video.h"

#include "formats/ffv1_encoder.h"

#include "libshared/atomic_output.h"
#include "libshared/context.h"
#include "libshared/error.h"
#include "libshared/geometry_image_normals.h"
#include "libshared/octahedral_representative.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
}

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdarg>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace gv {
namespace {

constexpr int max_size = 16385;
constexpr double paper_step = 0.01;     // the paper's 1 cm
constexpr double paper_extent = 2.55;   // 255 steps of 1 cm
const char* axis_name[] = {"x", "y", "z"};

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// The FFV1 decoder reports a slice whose CRC fails only in its log (and conceals the damage), so the log
// is how a damaged frame is noticed. Each reader's decoders point their `opaque` at that reader's flag:
// videos decoded at the same time on other threads (gv-play loads a graph's clips in parallel) must not
// see one another's errors.
void libav_log(void* avclass, int level, const char* format, va_list arguments) {
  if (level <= AV_LOG_ERROR && avclass && *static_cast<const AVClass**>(avclass) == avcodec_get_class()) {
    if (auto* failed = static_cast<std::atomic<bool>*>(static_cast<AVCodecContext*>(avclass)->opaque))
      *failed = true;
  }
  // libav's own lines would break the one-line error rule; they are shown only with -vv.
  if (context().verbose >= 2 && level <= AV_LOG_WARNING)
    av_log_default_callback(avclass, level, format, arguments);
}

void quiet_libav() { av_log_set_callback(libav_log); }

// Per pixel, the pixel whose value every pixel identified with it takes (octahedral_representative):
// quantising that one pixel keeps the seam identities exact.
std::vector<int> seam_representatives(int N) {
  std::vector<int> rep(static_cast<std::size_t>(N) * N);
  for (int i = 0; i < N * N; ++i) rep[static_cast<std::size_t>(i)] = octahedral_representative(i, N);
  return rep;
}

// The two pixel formats gv stores, both lossless in FFV1 with X, Y, Z (or R, G, B) as the red, green and
// blue channels: gbrp16le, planes in the order G, B, R; and bgr0, 8-bit bytes B, G, R, padding (FFV1
// codes 8-bit RGB only in this packed form, and skips the padding: 24 bits a pixel).
void store(AVFrame* f, int row, int col, int axis, uint16_t value) {
  if (f->format == AV_PIX_FMT_GBRP16LE) {
    int plane = (axis + 2) % 3;
    reinterpret_cast<uint16_t*>(f->data[plane] + static_cast<std::ptrdiff_t>(row) * f->linesize[plane])[col] = value;
  } else {
    f->data[0][static_cast<std::ptrdiff_t>(row) * f->linesize[0] + 4 * col + 2 - axis] = static_cast<uint8_t>(value);
  }
}

double load(const AVFrame* f, int row, int col, int axis) {
  if (f->format == AV_PIX_FMT_GBRP16LE) {
    int plane = (axis + 2) % 3;
    return reinterpret_cast<const uint16_t*>(f->data[plane] + static_cast<std::ptrdiff_t>(row) * f->linesize[plane])[col];
  }
  return f->data[0][static_cast<std::ptrdiff_t>(row) * f->linesize[0] + 4 * col + 2 - axis];
}

std::string header_json(const GeometryVideoHeader& h) {
  nlohmann::ordered_json j;
  j["gv"] = "geometry-video";
  j["version"] = 1;
  j["size"] = h.size;
  j["level"] = h.level;
  j["fps"] = h.fps;
  j["frames"] = h.frames;
  j["bits"] = h.bits;
  j["origin"] = {h.origin.x(), h.origin.y(), h.origin.z()};
  j["step"] = {h.step.x(), h.step.y(), h.step.z()};
  j["units"] = h.units;
  j["colour"] = h.colour;
  return j.dump();
}

GeometryVideoHeader parse_header(const std::string& text, const std::string& path) {
  const std::string not_gv = "not a gv geometry video";
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("gv", "") != "geometry-video")
    throw Error(path, not_gv + " (its comment tag holds no gv header)");
  auto bad = [&](const std::string& field) { return Error(path, not_gv + ": bad \"" + field + "\" in its header"); };
  auto number = [&](const char* field) {
    if (!j.contains(field) || !j[field].is_number() || !std::isfinite(j[field].get<double>())) throw bad(field);
    return j[field].get<double>();
  };
  auto vector = [&](const char* field) {
    if (!j.contains(field) || !j[field].is_array() || j[field].size() != 3) throw bad(field);
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      if (!j[field][k].is_number() || !std::isfinite(j[field][k].get<double>())) throw bad(field);
      v[k] = j[field][k].get<double>();
    }
    return v;
  };
  if (number("version") != 1) throw Error(path, "geometry video version " + j["version"].dump() + ", this gv reads 1");
  GeometryVideoHeader h;
  double size = number("size"), frames = number("frames"), bits = number("bits");
  if (size < 3 || size > max_size || std::fmod(size, 2) != 1) throw bad("size");
  if (frames < 0 || frames > 1e8 || std::floor(frames) != frames) throw bad("frames");
  if (bits != 8 && bits != 16) throw bad("bits");
  h.size = static_cast<int>(size);
  h.level = static_cast<int>(number("level"));
  h.frames = static_cast<int>(frames);
  h.bits = static_cast<int>(bits);
  h.fps = number("fps");
  if (h.fps <= 0 || h.fps > 1000) throw bad("fps");
  h.origin = vector("origin");
  h.step = vector("step");
  if (!(h.step.array() > 0).all()) throw bad("step");
  if (!j.contains("units") || !j["units"].is_string()) throw bad("units");
  h.units = j["units"].get<std::string>();
  if (!j.contains("colour") || !j["colour"].is_boolean()) throw bad("colour");
  h.colour = j["colour"].get<bool>();
  return h;
}

// A limit on the memory a file may ask for, against its size: a frame takes about 64 bytes a pixel
// here and in the decoder, and no clip of a surface compresses to 1/512 of that, so a header that claims
// more is damaged or hostile, and is refused before a frame is allocated. Below the floor every size is read.
constexpr std::uintmax_t memory_floor = std::uintmax_t(256) << 20, compression_limit = 512, frame_bytes_per_pixel = 64;

// libavformat's AVI demuxer allocates and clears what a chunk's size says before it reads the chunk, so
// a few hostile bytes can cost gigabytes and minutes (found by tests/fuzz/avi). The file holds RIFF
// chunks ('AVI ', then 'AVIX' past 1 GB), each a fourcc, a size and the data, LIST chunks holding chunks
// of their own: every chunk before the frames must lie inside its parent. A file cut short ends inside
// its frames' list (or its index), which is left to the reader to report at the frame where it stops.
// The walk is a loop over the chunks with the ends of the open lists, so nesting costs no stack; a file
// that is not RIFF at all is left to libav to name.
void check_riff(const std::string& path, std::uintmax_t file_size) {
  std::ifstream in(path, std::ios::binary);
  auto damaged = [&](std::uintmax_t at) {
    return Error(path, "not a readable AVI file (a chunk at byte " + std::to_string(at) +
                           " runs past the end of what holds it)");
  };
  std::vector<std::uintmax_t> ends = {file_size};
  std::uintmax_t pos = 0;
  while (pos < file_size) {
    while (pos >= ends.back() && ends.size() > 1) ends.pop_back();
    if (pos + 8 > ends.back()) throw damaged(pos);
    char chunk[12] = {};
    in.seekg(static_cast<std::streamoff>(pos));
    if (!in.read(chunk, 8)) throw damaged(pos);
    const std::string id(chunk, 4);
    if (pos == 0 && id != "RIFF") return;
    if ((id == "RIFF") != (ends.size() == 1)) throw Error(path, "not a readable AVI file (no RIFF chunk)");
    const auto* b = reinterpret_cast<const unsigned char*>(chunk);
    const std::uintmax_t size = b[4] | b[5] << 8 | b[6] << 16 | std::uintmax_t(b[7]) << 24;
    std::uintmax_t end = pos + 8 + size;
    std::string type;
    if ((id == "RIFF" || id == "LIST") && size >= 4) {
      if (!in.read(chunk + 8, 4)) throw damaged(pos);
      type.assign(chunk + 8, 4);
    }
    if (end > ends.back()) {
      if (id != "RIFF" && type != "movi" && id != "idx1") throw damaged(pos);
      end = ends.back();
    }
    // The frames' list holds only packets, which libav reads one at a time.
    if (!type.empty() && type != "movi") {
      ends.push_back(end);
      pos += 12;
      continue;
    }
    pos = std::min(end + (size & 1), ends.back());
  }
}

struct Demuxer {
  AVFormatContext* format = nullptr;
  ~Demuxer() { avformat_close_input(&format); }
};

// Opens path and checks that it is a gv geometry video, without decoding.
GeometryVideoHeader open_video(const std::string& path, Demuxer& demuxer) {
  quiet_libav();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder");
  if (std::filesystem::file_size(path, ec) == 0) throw Error(path, "empty file");
  check_riff(path, std::filesystem::file_size(path, ec));
  const AVInputFormat* avi = av_find_input_format("avi");
  if (int e = avformat_open_input(&demuxer.format, path.c_str(), avi, nullptr); e < 0)
    throw Error(path, "not a readable AVI file (" + av_message(e) + ")");
  AVDictionaryEntry* comment = av_dict_get(demuxer.format->metadata, "comment", nullptr, 0);
  if (!comment) throw Error(path, "not a gv geometry video (no comment tag with its header)");
  GeometryVideoHeader h = parse_header(comment->value, path);
  for (const char* key : {"software", "encoder", "ISFT"}) // as libavformat versions name ISFT
    if (AVDictionaryEntry* software = av_dict_get(demuxer.format->metadata, key, nullptr, 0)) {
      h.provenance = software->value;
      break;
    }
  const std::uintmax_t memory = std::uintmax_t(h.size) * h.size * frame_bytes_per_pixel;
  if (memory > memory_floor && memory / compression_limit > std::filesystem::file_size(path, ec))
    throw Error(path, "frames of " + std::to_string(h.size) + "×" + std::to_string(h.size) + " would take " +
                          std::to_string(memory >> 20) + " MiB each, in a file of " +
                          std::to_string(std::filesystem::file_size(path, ec)) + " bytes: damaged");
  if (demuxer.format->nb_streams != 2) throw Error(path, "not a gv geometry video: " + std::to_string(demuxer.format->nb_streams) + " streams, not 2");
  for (unsigned s = 0; s < 2; ++s) {
    const AVCodecParameters* p = demuxer.format->streams[s]->codecpar;
    if (p->codec_type != AVMEDIA_TYPE_VIDEO || p->codec_id != AV_CODEC_ID_FFV1)
      throw Error(path, "not a gv geometry video: stream " + std::to_string(s) + " is not FFV1 video");
    if (p->width != h.size || p->height != h.size)
      throw Error(path, "stream " + std::to_string(s) + " is " + std::to_string(p->width) + "×" +
                            std::to_string(p->height) + ", the header says " + std::to_string(h.size));
  }
  return h;
}

AVCodecContext* open_encoder(AVPixelFormat pixel_format, const GeometryVideoHeader& h, const std::string& path) {
  Ffv1Settings settings;
  settings.width = settings.height = h.size;
  settings.pixel_format = pixel_format;
  settings.rate = av_d2q(h.fps, 1001000);
  settings.bitexact = settings.global_header = true;
  // Version 3 with a fixed slice count: slices carry CRCs (damage is detected on decode) and the bytes
  // do not depend on the thread count.
  settings.level = 3;
  settings.slices = 4;
  settings.slice_crc = true;
  settings.threads = static_cast<int>(context().threads);
  return open_ffv1_encoder(settings, path);
}

} // namespace

GeometryVideoHeader geometry_video_quantisation(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                                bool paper, const std::string& file) {
  if (!lo.allFinite() || !hi.allFinite() || !(lo.array() <= hi.array()).all())
    throw Error(file, "no valid bounding box of the positions");
  GeometryVideoHeader h;
  h.origin = lo;
  h.bits = paper ? 8 : 16;
  for (int k = 0; k < 3; ++k) {
    double extent = hi[k] - lo[k];
    if (paper) {
      if (extent > paper_extent + 1e-9) {
        std::ostringstream why;
        why << "extent " << extent << " m along " << axis_name[k]
            << " exceeds the paper's 2.55 m (8 bits at 1 cm); leave out --paper for 16 bits";
        throw Error(file, why.str());
      }
      h.step[k] = paper_step;
    } else {
      // A flat axis still needs a positive step; any will do since every value quantises to 0.
      h.step[k] = extent > 0 ? extent / 65535.0 : 1e-6;
    }
  }
  return h;
}

struct GeometryVideoWriter::State {
  std::string path;
  GeometryVideoHeader header;
  AtomicOutput output;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder[2] = {nullptr, nullptr};
  AVStream* stream[2] = {nullptr, nullptr};
  AVFrame* frame[2] = {nullptr, nullptr};
  AVPacket* packet = nullptr;
  std::vector<int> representative;
  int added = 0;
  bool finished = false;

  State(const std::string& p, const GeometryVideoHeader& h) : path(p), header(h), output(p) {}
  ~State() {
    for (auto& f : frame) av_frame_free(&f);
    for (auto& e : encoder) avcodec_free_context(&e);
    av_packet_free(&packet);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  void drain(int s) {
    for (;;) {
      int e = avcodec_receive_packet(encoder[s], packet);
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return;
      if (e < 0) throw Error(path, "FFV1 encoding failed: " + av_message(e));
      av_packet_rescale_ts(packet, encoder[s]->time_base, stream[s]->time_base);
      packet->stream_index = s;
      if (int w = av_interleaved_write_frame(format, packet); w < 0)
        throw Error(path, "cannot write: " + av_message(w));
    }
  }

  void encode(int s, AVFrame* f) {
    if (int e = avcodec_send_frame(encoder[s], f); e < 0)
      throw Error(path, "FFV1 encoding failed: " + av_message(e));
    drain(s);
  }
};

GeometryVideoWriter::GeometryVideoWriter(const std::string& path, const GeometryVideoHeader& header)
    : state_(std::make_unique<State>(path, header)) {
  quiet_libav();
  State& s = *state_;
  if (header.size < 3 || header.size > max_size || header.size % 2 == 0)
    throw Error(path, "size " + std::to_string(header.size) + ": the octahedral layout needs an odd N ≥ 3");
  if (header.bits != 8 && header.bits != 16) throw Error(path, "positions are stored in 8 or 16 bits");
  if (!(header.fps > 0 && header.fps <= 1000)) throw Error(path, "absurd frame rate");
  if (!(header.step.array() > 0).all() || !header.origin.allFinite())
    throw Error(path, "no valid quantisation step");
  std::string temp = s.output.temp_path().string();
  if (int e = avformat_alloc_output_context2(&s.format, nullptr, "avi", temp.c_str()); e < 0)
    throw Error(path, "cannot make an AVI: " + av_message(e));
  s.format->flags |= AVFMT_FLAG_BITEXACT;
  av_dict_set(&s.format->metadata, "comment", header_json(header).c_str(), 0);
  // RIFF ISFT by its own name: libavformat drops an "encoder" tag from bit-exact files (ffprobe shows the
  // tag as "software").
  av_dict_set(&s.format->metadata, "ISFT", provenance().c_str(), 0);
  AVPixelFormat formats[2] = {header.bits == 16 ? AV_PIX_FMT_GBRP16LE : AV_PIX_FMT_BGR0, AV_PIX_FMT_BGR0};
  for (int k = 0; k < 2; ++k) {
    s.encoder[k] = open_encoder(formats[k], header, path);
    s.stream[k] = avformat_new_stream(s.format, nullptr);
    s.stream[k]->time_base = s.encoder[k]->time_base;
    avcodec_parameters_from_context(s.stream[k]->codecpar, s.encoder[k]);
    s.frame[k] = av_frame_alloc();
    s.frame[k]->format = formats[k];
    s.frame[k]->width = s.frame[k]->height = header.size;
    if (av_frame_get_buffer(s.frame[k], 0) < 0) throw Error(path, "out of memory");
  }
  s.packet = av_packet_alloc();
  if (int e = avio_open(&s.format->pb, temp.c_str(), AVIO_FLAG_WRITE); e < 0)
    throw Error(path, "cannot write: " + av_message(e));
  if (int e = avformat_write_header(s.format, nullptr); e < 0)
    throw Error(path, "cannot write the AVI header: " + av_message(e));
  s.representative = seam_representatives(header.size);
}

GeometryVideoWriter::~GeometryVideoWriter() = default;

void GeometryVideoWriter::add(const GeometryImage& image, const std::string& source) {
  State& s = *state_;
  const GeometryVideoHeader& h = s.header;
  if (s.finished) throw Error(s.path, "frame added after the last");
  if (image.size != h.size)
    throw Error(source, std::to_string(image.size) + "×" + std::to_string(image.size) + ", but the clip's frames are " +
                            std::to_string(h.size) + "×" + std::to_string(h.size));
  if (s.added == h.frames) throw Error(source, "more frames than the " + std::to_string(h.frames) + " announced");
  int N = h.size;
  double top = h.bits == 16 ? 65535 : 255;
  for (int k = 0; k < 2; ++k)
    if (av_frame_make_writable(s.frame[k]) < 0) throw Error(s.path, "out of memory");

  for (int i = 0; i < N * N; ++i) {
    int row = i / N, col = i % N, from = s.representative[i];
    const Eigen::Vector3f& p = image.position[from];
    for (int axis = 0; axis < 3; ++axis) {
      double q = std::round((p[axis] - h.origin[axis]) / h.step[axis]);
      if (!(q >= 0 && q <= top)) {
        std::ostringstream why;
        why << "position " << p[axis] << " along " << axis_name[axis] << " at row " << from / N << ", column "
            << from % N << " lies outside the clip's box";
        throw Error(source, why.str());
      }
      store(s.frame[0], row, col, axis, static_cast<uint16_t>(q));
      double c = image.colour.empty() ? 0.0 : image.colour[from][axis];
      c = std::isfinite(c) ? std::clamp(c, 0.0, 1.0) : 0.0;
      store(s.frame[1], row, col, axis, static_cast<uint16_t>(std::lround(c * 255.0)));
    }
  }
  for (int k = 0; k < 2; ++k) {
    s.frame[k]->pts = s.added;
    s.encode(k, s.frame[k]);
  }
  ++s.added;
}

void GeometryVideoWriter::finish() {
  State& s = *state_;
  if (s.added != s.header.frames)
    throw Error(s.path, std::to_string(s.added) + " frames written, " + std::to_string(s.header.frames) + " announced");
  for (int k = 0; k < 2; ++k) s.encode(k, nullptr);
  if (int e = av_write_trailer(s.format); e < 0) throw Error(s.path, "cannot write: " + av_message(e));
  if (int e = avio_closep(&s.format->pb); e < 0) throw Error(s.path, "cannot write: " + av_message(e));
  s.finished = true;
  s.output.commit();
}

GeometryVideoHeader read_geometry_video_header(const std::string& path) {
  Demuxer demuxer;
  return open_video(path, demuxer);
}

struct GeometryVideoReader::State {
  std::string path;
  Demuxer demuxer;
  GeometryVideoHeader header;
  AVCodecContext* decoder[2] = {nullptr, nullptr};
  std::deque<AVFrame*> queue[2];
  AVPacket* packet = nullptr;
  bool flushed = false;
  int delivered = 0;
  std::atomic<bool> failed{false}; // set by libav_log for this reader's decoders

  ~State() {
    for (auto& q : queue)
      for (AVFrame* f : q) av_frame_free(&f);
    for (auto& d : decoder) avcodec_free_context(&d);
    av_packet_free(&packet);
  }

  void receive(int s) {
    for (;;) {
      AVFrame* f = av_frame_alloc();
      int e = avcodec_receive_frame(decoder[s], f);
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) {
        av_frame_free(&f);
        return;
      }
      if (e < 0 || f->decode_error_flags != 0) {
        av_frame_free(&f);
        throw damaged(e < 0 ? av_message(e) : "decoding error");
      }
      queue[s].push_back(f);
    }
  }

  Error damaged(const std::string& why) const {
    return Error(path, "damaged at frame " + std::to_string(delivered) + " (" + why + ")");
  }

  // Reads packets until both streams have a frame waiting or the file ends.
  void fill() {
    while ((queue[0].empty() || queue[1].empty()) && !flushed) {
      int e = av_read_frame(demuxer.format, packet);
      if (e == AVERROR_EOF) {
        for (int s = 0; s < 2; ++s) {
          avcodec_send_packet(decoder[s], nullptr);
          receive(s);
        }
        flushed = true;
        return;
      }
      if (e < 0) throw damaged(av_message(e));
      int s = packet->stream_index;
      if (s == 0 || s == 1) {
        if (packet->flags & AV_PKT_FLAG_CORRUPT) throw damaged("corrupt packet");
        failed = false;
        int sent = avcodec_send_packet(decoder[s], packet);
        av_packet_unref(packet);
        if (sent < 0 && sent != AVERROR(EAGAIN)) throw damaged(av_message(sent));
        receive(s);
        if (failed) throw damaged("a slice fails its CRC");
      } else {
        av_packet_unref(packet);
      }
    }
  }
};

GeometryVideoReader::GeometryVideoReader(const std::string& path) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = path;
  s.header = open_video(path, s.demuxer);
  for (int k = 0; k < 2; ++k) {
    const AVCodec* codec = avcodec_find_decoder(AV_CODEC_ID_FFV1);
    if (!codec) throw Error(path, "this libavcodec has no FFV1 decoder");
    s.decoder[k] = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(s.decoder[k], s.demuxer.format->streams[k]->codecpar);
    s.decoder[k]->err_recognition = AV_EF_CRCCHECK | AV_EF_EXPLODE | AV_EF_BITSTREAM;
    s.decoder[k]->thread_type = FF_THREAD_SLICE;
    s.decoder[k]->thread_count = static_cast<int>(context().threads);
    s.decoder[k]->opaque = &s.failed;
    if (int e = avcodec_open2(s.decoder[k], codec, nullptr); e < 0)
      throw Error(path, "damaged stream header (" + av_message(e) + ")");
  }
  s.packet = av_packet_alloc();
}

GeometryVideoReader::~GeometryVideoReader() = default;

const GeometryVideoHeader& GeometryVideoReader::header() const { return state_->header; }

bool GeometryVideoReader::read(GeometryImage& image) {
  State& s = *state_;
  const GeometryVideoHeader& h = s.header;
  s.fill();
  if (s.queue[0].empty() || s.queue[1].empty()) {
    if (s.delivered < h.frames || !s.queue[0].empty() || !s.queue[1].empty())
      throw Error(s.path, "truncated: " + std::to_string(s.delivered) + " of " + std::to_string(h.frames) + " frames");
    return false;
  }
  if (s.delivered == h.frames) throw Error(s.path, "more frames than the header's " + std::to_string(h.frames));
  AVFrame* geometry = s.queue[0].front();
  AVFrame* colour = s.queue[1].front();
  s.queue[0].pop_front();
  s.queue[1].pop_front();
  struct Free {
    AVFrame*& f;
    ~Free() { av_frame_free(&f); }
  } free_geometry{geometry}, free_colour{colour};

  int N = h.size;
  AVPixelFormat expected = h.bits == 16 ? AV_PIX_FMT_GBRP16LE : AV_PIX_FMT_BGR0;
  if (geometry->format != expected || colour->format != AV_PIX_FMT_BGR0 || geometry->width != N ||
      geometry->height != N || colour->width != N || colour->height != N)
    throw s.damaged("frames of another kind than the header says");

  image.size = N;
  image.units = h.units;
  image.position.assign(static_cast<std::size_t>(N) * N, Eigen::Vector3f::Zero());
  image.colour.assign(h.colour ? image.position.size() : 0, Eigen::Vector3f::Zero());
  for (int row = 0; row < N; ++row)
    for (int col = 0; col < N; ++col) {
      std::size_t i = static_cast<std::size_t>(row) * N + col;
      for (int axis = 0; axis < 3; ++axis) {
        image.position[i][axis] = static_cast<float>(h.origin[axis] + load(geometry, row, col, axis) * h.step[axis]);
        if (h.colour) image.colour[i][axis] = static_cast<float>(load(colour, row, col, axis) / 255.0);
      }
    }
  image.normal = geometry_image_normals(image.position, N);
  ++s.delivered;
  return true;
}

} // namespace gv

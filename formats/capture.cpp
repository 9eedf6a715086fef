#include "formats/capture.h"
#include "formats/frame_image.h"
#include "formats/png.h"

#include "libshared/error.h"
#include "libshared/parallel_for.h"

#include <opencv2/imgproc.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>
}

#include <dlfcn.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

namespace fs = std::filesystem;

namespace gv {
namespace {

void check_size(const cv::Mat& image, const Camera& camera, const fs::path& path) {
  if (image.cols != camera.width || image.rows != camera.height)
    throw Error(path.string(), "image is " + std::to_string(image.cols) + "×" + std::to_string(image.rows) +
                                   ", camera " + camera.name + " is " + std::to_string(camera.width) + "×" +
                                   std::to_string(camera.height));
}

const char* const video_extensions[] = {".avi", ".mkv", ".mp4"};

// libav, loaded when a capture first opens a video: a capture of PNG frames, the usual case, then starts
// without mapping libav and the hundred libraries it pulls in, a tenth of a second of CPU per process.
struct Libav {
  decltype(&::av_strerror) av_strerror;
  decltype(&::av_log_set_level) av_log_set_level;
  decltype(&::av_dict_set) av_dict_set;
  decltype(&::av_dict_free) av_dict_free;
  decltype(&::av_frame_alloc) av_frame_alloc;
  decltype(&::av_frame_free) av_frame_free;
  decltype(&::av_frame_unref) av_frame_unref;
  decltype(&::av_packet_alloc) av_packet_alloc;
  decltype(&::av_packet_free) av_packet_free;
  decltype(&::av_packet_unref) av_packet_unref;
  decltype(&::avcodec_alloc_context3) avcodec_alloc_context3;
  decltype(&::avcodec_free_context) avcodec_free_context;
  decltype(&::avcodec_parameters_to_context) avcodec_parameters_to_context;
  decltype(&::avcodec_open2) avcodec_open2;
  decltype(&::avcodec_send_packet) avcodec_send_packet;
  decltype(&::avcodec_receive_frame) avcodec_receive_frame;
  decltype(&::avformat_open_input) avformat_open_input;
  decltype(&::avformat_close_input) avformat_close_input;
  decltype(&::avformat_find_stream_info) avformat_find_stream_info;
  decltype(&::av_find_best_stream) av_find_best_stream;
  decltype(&::av_read_frame) av_read_frame;
  decltype(&::sws_getCachedContext) sws_getCachedContext;
  decltype(&::sws_scale) sws_scale;
  decltype(&::sws_freeContext) sws_freeContext;
};

#define GV_SONAME(library, major) "lib" #library ".so." AV_STRINGIFY(major)

// Throws Error(path, reason) when libav cannot be loaded; the libraries stay loaded.
const Libav& libav(const fs::path& path) {
  static const Libav loaded = [&] {
    auto open = [&](const char* soname) {
      void* library = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
      if (!library) throw Error(path.string(), std::string("cannot decode videos: ") + dlerror());
      return library;
    };
    void* util = open(GV_SONAME(avutil, LIBAVUTIL_VERSION_MAJOR));
    void* codec = open(GV_SONAME(avcodec, LIBAVCODEC_VERSION_MAJOR));
    void* format = open(GV_SONAME(avformat, LIBAVFORMAT_VERSION_MAJOR));
    void* scale = open(GV_SONAME(swscale, LIBSWSCALE_VERSION_MAJOR));
    Libav l;
    auto bind = [&](void* library, const char* name, auto& function) {
      function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(dlsym(library, name));
      if (!function) throw Error(path.string(), std::string("cannot decode videos: no ") + name + " in libav");
    };
    bind(util, "av_strerror", l.av_strerror);
    bind(util, "av_log_set_level", l.av_log_set_level);
    bind(util, "av_dict_set", l.av_dict_set);
    bind(util, "av_dict_free", l.av_dict_free);
    bind(util, "av_frame_alloc", l.av_frame_alloc);
    bind(util, "av_frame_free", l.av_frame_free);
    bind(util, "av_frame_unref", l.av_frame_unref);
    bind(codec, "av_packet_alloc", l.av_packet_alloc);
    bind(codec, "av_packet_free", l.av_packet_free);
    bind(codec, "av_packet_unref", l.av_packet_unref);
    bind(codec, "avcodec_alloc_context3", l.avcodec_alloc_context3);
    bind(codec, "avcodec_free_context", l.avcodec_free_context);
    bind(codec, "avcodec_parameters_to_context", l.avcodec_parameters_to_context);
    bind(codec, "avcodec_open2", l.avcodec_open2);
    bind(codec, "avcodec_send_packet", l.avcodec_send_packet);
    bind(codec, "avcodec_receive_frame", l.avcodec_receive_frame);
    bind(format, "avformat_open_input", l.avformat_open_input);
    bind(format, "avformat_close_input", l.avformat_close_input);
    bind(format, "avformat_find_stream_info", l.avformat_find_stream_info);
    bind(format, "av_find_best_stream", l.av_find_best_stream);
    bind(format, "av_read_frame", l.av_read_frame);
    bind(scale, "sws_getCachedContext", l.sws_getCachedContext);
    bind(scale, "sws_scale", l.sws_scale);
    bind(scale, "sws_freeContext", l.sws_freeContext);
    // libav reports problems on stderr by itself; a gv tool says what is wrong in one line.
    l.av_log_set_level(AV_LOG_QUIET);
    return l;
  }();
  return loaded;
}

#undef GV_SONAME

std::string av_reason(const Libav& av, int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av.av_strerror(code, text, sizeof text);
  return text;
}

// One camera's video, decoded in order. Reading frame F after frame F-1 costs one frame; going back
// reopens the file, which is what a per-frame tool reading one frame pays anyway. The decoders refuse
// frames much larger than the camera's (the margin is for the macroblocks a codec rounds its frames up
// to): a few bytes of a hostile stream can announce a frame of gigabytes, which libav would allocate
// (even while it probes the stream) before the size is checked.
class VideoReader {
public:
  VideoReader(fs::path path, const Camera& camera)
      : av_(libav(path)), path_(std::move(path)), camera_(camera),
        max_pixels_(std::to_string((camera.width + 128LL) * (camera.height + 128LL))) {
    try {
      open();
    } catch (...) {
      close();
      throw;
    }
  }
  ~VideoReader() { close(); }
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  int frame_count() {
    const AVStream* s = format_->streams[stream_];
    if (s->nb_frames > 0) return int(s->nb_frames);
    // Containers such as Matroska do not store the count: count the stream's packets.
    reopen();
    int count = 0;
    while (av_.av_read_frame(format_, packet_) >= 0) {
      if (packet_->stream_index == stream_) ++count;
      av_.av_packet_unref(packet_);
    }
    reopen();
    return count;
  }

  cv::Mat read(int frame) {
    if (frame < next_) reopen();
    while (next_ <= frame) {
      if (!decode_next()) throw Error(path_.string(), "no frame " + std::to_string(frame) + " (the video has " +
                                                          std::to_string(next_) + ")");
      ++next_;
    }
    return last_.clone();
  }

private:
  [[noreturn]] void fail(const std::string& reason) const { throw Error(path_.string(), reason); }

  void open() {
    if (int e = av_.avformat_open_input(&format_, path_.c_str(), nullptr, nullptr); e < 0)
      fail("cannot open video: " + av_reason(av_, e));
    // The probing decoders, one per stream, get the same limit as the decoder that follows.
    std::vector<AVDictionary*> limits(format_->nb_streams, nullptr);
    for (AVDictionary*& d : limits) av_.av_dict_set(&d, "max_pixels", max_pixels_.c_str(), 0);
    const int probed = av_.avformat_find_stream_info(format_, limits.data());
    for (AVDictionary*& d : limits) av_.av_dict_free(&d);
    if (probed < 0) fail("corrupt video: " + av_reason(av_, probed));
    const AVCodec* codec = nullptr;
    stream_ = av_.av_find_best_stream(format_, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (stream_ < 0 || !codec) fail("no video stream that libav can decode");
    const AVCodecParameters* p = format_->streams[stream_]->codecpar;
    if (static_cast<long long>(p->width) * p->height > static_cast<long long>(camera_.width) * camera_.height)
      fail("video is " + std::to_string(p->width) + "×" + std::to_string(p->height) + ", camera " + camera_.name +
           " is " + std::to_string(camera_.width) + "×" + std::to_string(camera_.height));
    codec_ = av_.avcodec_alloc_context3(codec);
    packet_ = av_.av_packet_alloc();
    decoded_ = av_.av_frame_alloc();
    if (!codec_ || !packet_ || !decoded_) fail("out of memory");
    av_.avcodec_parameters_to_context(codec_, format_->streams[stream_]->codecpar);
    codec_->thread_count = 1; // frame threading would make the decoder's output order depend on timing
    AVDictionary* limit = nullptr;
    av_.av_dict_set(&limit, "max_pixels", max_pixels_.c_str(), 0);
    struct Free {
      const Libav& av;
      AVDictionary*& d;
      ~Free() { av.av_dict_free(&d); }
    } free_limit{av_, limit};
    if (int e = av_.avcodec_open2(codec_, codec, &limit); e < 0) fail("cannot decode video: " + av_reason(av_, e));
    next_ = 0;
    at_end_ = false;
  }

  void close() {
    av_.sws_freeContext(scale_);
    scale_ = nullptr;
    av_.av_frame_free(&decoded_);
    av_.av_packet_free(&packet_);
    av_.avcodec_free_context(&codec_);
    av_.avformat_close_input(&format_);
  }

  void reopen() {
    close();
    open();
  }

  bool decode_next() {
    for (;;) {
      const int got = av_.avcodec_receive_frame(codec_, decoded_);
      if (got == 0) {
        convert();
        return true;
      }
      if (got == AVERROR_EOF) return false;
      if (got != AVERROR(EAGAIN)) fail("corrupt video: " + av_reason(av_, got));
      if (at_end_) return false;
      const int read = av_.av_read_frame(format_, packet_);
      if (read == AVERROR_EOF) {
        at_end_ = true;
        av_.avcodec_send_packet(codec_, nullptr);
        continue;
      }
      if (read < 0) fail("corrupt video: " + av_reason(av_, read));
      if (packet_->stream_index == stream_) {
        const int sent = av_.avcodec_send_packet(codec_, packet_);
        av_.av_packet_unref(packet_);
        if (sent < 0 && sent != AVERROR(EAGAIN)) fail("corrupt video: " + av_reason(av_, sent));
      } else {
        av_.av_packet_unref(packet_);
      }
    }
  }

  void convert() {
    const int w = decoded_->width, h = decoded_->height;
    scale_ = av_.sws_getCachedContext(scale_, w, h, AVPixelFormat(decoded_->format), w, h, AV_PIX_FMT_BGR24,
                                  SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
    if (!scale_) fail("cannot convert the video's pixel format");
    last_.create(h, w, CV_8UC3);
    uint8_t* planes[4] = {last_.data, nullptr, nullptr, nullptr};
    int strides[4] = {int(last_.step[0]), 0, 0, 0};
    av_.sws_scale(scale_, decoded_->data, decoded_->linesize, 0, h, planes, strides);
    av_.av_frame_unref(decoded_);
  }

  const Libav& av_;
  fs::path path_;
  const Camera camera_;
  std::string max_pixels_; // libav's "max_pixels" option
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVPacket* packet_ = nullptr;
  AVFrame* decoded_ = nullptr;
  SwsContext* scale_ = nullptr;
  int stream_ = -1;
  int next_ = 0;
  bool at_end_ = false;
  cv::Mat last_;
};

} // namespace

struct Capture::Videos {
  std::mutex lock;
  std::map<fs::path, std::unique_ptr<VideoReader>> open;

  // Runs fn on the open reader of a video; a reader that failed is dropped, so that the next call
  // starts afresh instead of using a half-closed decoder.
  template <class Fn>
  auto with(const fs::path& path, const Camera& camera, Fn fn) {
    std::lock_guard<std::mutex> hold(lock);
    auto& reader = open[path];
    try {
      if (!reader) reader = std::make_unique<VideoReader>(path, camera);
      return fn(*reader);
    } catch (...) {
      open.erase(path);
      throw;
    }
  }
};

Capture::Capture(fs::path dir) : dir_(std::move(dir)), videos_(std::make_shared<Videos>()) {
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) throw Error(dir_.string(), "not a capture folder");
  rig_ = read_rig((dir_ / "cameras.yaml").string());
}

std::vector<std::string> Capture::motions() const {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string motion = entry.path().filename().string();
    if (!entry.is_directory(ec) || motion.starts_with(".")) continue;
    for (int c = 0; c < int(rig_.cameras.size()); ++c)
      if (fs::is_directory(entry.path() / rig_.cameras[c].name, ec) || !video_path(motion, c).empty() ||
          fs::is_directory(entry.path() / "mask" / rig_.cameras[c].name, ec)) {
        found.push_back(motion);
        break;
      }
  }
  std::sort(found.begin(), found.end());
  return found;
}

fs::path Capture::video_path(const std::string& motion, int camera) const {
  std::error_code ec;
  for (const char* extension : video_extensions) {
    fs::path path = dir_ / motion / (rig_.cameras.at(camera).name + extension);
    if (fs::is_regular_file(path, ec)) return path;
  }
  return {};
}

int Capture::frame_count(const std::string& motion) const {
  fs::path folder = dir_ / motion / rig_.cameras.at(0).name;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    const fs::path video = video_path(motion, 0);
    if (!video.empty()) return videos_->with(video, rig_.cameras[0], [](VideoReader& r) { return r.frame_count(); });
    // A capture of silhouettes only (the MIT set's).
    folder = dir_ / motion / "mask" / rig_.cameras[0].name;
    if (!fs::is_directory(folder, ec))
      throw Error((dir_ / motion).string(), "no frames, video or masks of camera " + rig_.cameras[0].name);
  }
  const fs::path first = frame_file(folder, 0);
  if (first.empty()) throw Error(folder.string(), "no frame " + frame_name(0) + ".png (or .jpg, .tif, .dpx, .exr)");
  const std::string extension = first.extension().string();
  int count = 1;
  while (fs::exists(folder / (frame_name(count) + extension), ec)) ++count;
  return count;
}

fs::path Capture::frame_file(const fs::path& folder, int frame) {
  std::error_code ec;
  const fs::path png = folder / (frame_name(frame) + ".png");
  if (fs::exists(png, ec)) return png;
  for (std::string extension : frame_image_extensions)
    for (int upper = 0; upper < 2; ++upper) {
      if (upper) std::transform(extension.begin(), extension.end(), extension.begin(), ::toupper);
      const fs::path path = folder / (frame_name(frame) + extension);
      if (fs::exists(path, ec)) return path;
    }
  const fs::path upper_png = folder / (frame_name(frame) + ".PNG");
  return fs::exists(upper_png, ec) ? upper_png : fs::path();
}

fs::path Capture::image_path(const std::string& motion, int camera, int frame) const {
  const fs::path folder = dir_ / motion / rig_.cameras.at(camera).name;
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    if (fs::path video = video_path(motion, camera); !video.empty()) return video;
  const fs::path found = frame_file(folder, frame);
  return found.empty() ? folder / (frame_name(frame) + ".png") : found;
}

fs::path Capture::mask_path(const std::string& motion, int camera, int frame) const {
  return dir_ / motion / "mask" / rig_.cameras.at(camera).name / (frame_name(frame) + ".png");
}

cv::Mat Capture::image(const std::string& motion, int camera, int frame) const {
  if (frame < 0) throw Error((dir_ / motion).string(), "frame " + std::to_string(frame) + " is negative");
  const fs::path path = image_path(motion, camera, frame);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string(), "no such frame");
  const bool still = path.extension() == ".png" || path.extension() == ".PNG" || is_frame_image_extension(path);
  cv::Mat image = still ? read_image_file(path)
                        : videos_->with(path, rig_.cameras[camera], [&](VideoReader& r) { return r.read(frame); });
  check_size(image, rig_.cameras[camera], path);
  return image;
}

cv::Mat Capture::mask(const std::string& motion, int camera, int frame) const {
  if (frame < 0) throw Error((dir_ / motion).string(), "frame " + std::to_string(frame) + " is negative");
  const fs::path path = mask_path(motion, camera, frame);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path.string(), "no such mask");
  cv::Mat mask = read_png(path, PngChannels::grey);
  check_size(mask, rig_.cameras[camera], path);
  cv::threshold(mask, mask, 127, 255, cv::THRESH_BINARY);
  return mask;
}

namespace {

// read(c) for every camera c but `skip`, in parallel; of several bad cameras, the first one's error is
// rethrown whatever the timing (parallel_for's rule).
template <class Read> std::vector<cv::Mat> every_camera(std::size_t cameras, int skip, Read read) {
  std::vector<cv::Mat> out(cameras);
  parallel_for(cameras, [&](std::size_t c) {
    if (static_cast<int>(c) != skip) out[c] = read(static_cast<int>(c));
  });
  return out;
}

} // namespace

std::vector<cv::Mat> Capture::images(const std::string& motion, int frame, int skip) const {
  return every_camera(rig_.cameras.size(), skip, [&](int c) { return image(motion, c, frame); });
}

std::vector<cv::Mat> Capture::masks(const std::string& motion, int frame) const {
  return every_camera(rig_.cameras.size(), -1, [&](int c) { return mask(motion, c, frame); });
}

std::string Capture::frame_name(int frame) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d", frame);
  return name;
}

} // namespace gv

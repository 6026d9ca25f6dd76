#include "render/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <filesystem>

namespace herbert::render {
namespace {

/// x264's speed/size trade-off (chosen: "veryfast" keeps encoding well under the render cost).
constexpr const char* kX264Preset = "veryfast";

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path, temp_path;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool finished = false;

  ~Impl() {
    sws_freeContext(scaler);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    if (format) {
      avio_closep(&format->pb);
      avformat_free_context(format);
    }
    std::error_code ignored;  // nothing more to do about a temporary that will not go
    if (!finished) std::filesystem::remove(temp_path, ignored);
  }

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw VideoError(path + ": " + what + ": " + avError(code));
  }

  /// Sends one frame (null: end of stream) and writes every packet the encoder has ready.
  void encode(const AVFrame* input) {
    if (const int e = avcodec_send_frame(codec, input); e < 0) fail("cannot encode a frame", e);
    for (;;) {
      const int e = avcodec_receive_packet(codec, packet);
      if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return;
      if (e < 0) fail("cannot encode a frame", e);
      // Each frame lasts one tick: without it the MP4 gives the last frame no time at all.
      packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int w = av_interleaved_write_frame(format, packet); w < 0) fail("cannot write", w);
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, const VideoSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.path = path;
  s.temp_path = path + ".partial";
  // libx264 reports its settings and statistics at the info level: keep stderr for problems.
  av_log_set_level(AV_LOG_WARNING);
  // Debian's libavcodec encodes H.264 only through libx264; take any other H.264 encoder if not.
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!h264) throw VideoError(path + ": this libavcodec has no H.264 encoder (Debian's links libx264)");
  // The muxer is named, not guessed from the file name: the temporary's name ends in .partial.
  if (const int e = avformat_alloc_output_context2(&s.format, nullptr, "mp4", s.temp_path.c_str()); e < 0)
    s.fail("cannot set up an MP4 file", e);
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(h264);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.stream || !s.codec || !s.frame || !s.packet) throw VideoError(path + ": out of memory");
  s.codec->width = settings.width_px;
  s.codec->height = settings.height_px;
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->time_base = AVRational{1, settings.frames_per_s};
  s.codec->framerate = AVRational{settings.frames_per_s, 1};
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // Options another H.264 encoder lacks are simply not set.
  av_opt_set(s.codec->priv_data, "preset", kX264Preset, 0);
  av_opt_set(s.codec->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
  if (const int e = avcodec_open2(s.codec, h264, nullptr); e < 0) s.fail("cannot open the H.264 encoder", e);
  if (const int e = avcodec_parameters_from_context(s.stream->codecpar, s.codec); e < 0)
    s.fail("cannot set up the video stream", e);
  s.stream->time_base = s.codec->time_base;
  if (const int e = avio_open(&s.format->pb, s.temp_path.c_str(), AVIO_FLAG_WRITE); e < 0)
    s.fail("cannot be written", e);
  // The index goes to the front so that a browser can start playing before the whole file arrives.
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  const int header = avformat_write_header(s.format, &options);
  av_dict_free(&options);
  if (header < 0) s.fail("cannot write the MP4 header", header);

  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = settings.width_px;
  s.frame->height = settings.height_px;
  if (const int e = av_frame_get_buffer(s.frame, 0); e < 0) s.fail("cannot allocate a frame", e);
  s.scaler = sws_getContext(settings.width_px, settings.height_px, AV_PIX_FMT_BGR0, settings.width_px,
                            settings.height_px, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!s.scaler) throw VideoError(path + ": cannot convert BGRX to YUV 4:2:0");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::addFrame(const std::uint8_t* bgrx, int stride_bytes) {
  Impl& s = *impl_;
  if (const int e = av_frame_make_writable(s.frame); e < 0) s.fail("cannot allocate a frame", e);
  const std::uint8_t* const source[1] = {bgrx};
  const int source_stride[1] = {stride_bytes};
  sws_scale(s.scaler, source, source_stride, 0, settings_.height_px, s.frame->data, s.frame->linesize);
  s.frame->pts = frames_++;
  s.encode(s.frame);
}

void VideoEncoder::finish() {
  Impl& s = *impl_;
  s.encode(nullptr);
  if (const int e = av_write_trailer(s.format); e < 0) s.fail("cannot finish the MP4 file", e);
  if (const int e = avio_closep(&s.format->pb); e < 0) s.fail("cannot be written", e);
  std::error_code error;
  std::filesystem::rename(s.temp_path, s.path, error);
  if (error) throw VideoError(s.path + ": cannot rename the finished video into place: " + error.message());
  s.finished = true;
}

}  // namespace herbert::render

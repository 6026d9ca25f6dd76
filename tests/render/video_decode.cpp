#include "tests/render/video_decode.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <stdexcept>

namespace herbert::test_support {

const std::vector<std::uint8_t>& DecodedVideo::frame(int index) const {
  for (const auto& [i, rgb] : kept)
    if (i == index) return rgb;
  throw std::out_of_range("frame " + std::to_string(index) + " was not kept");
}

DecodedVideo decodeVideo(const std::string& path, const std::set<int>& keep) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error(path + ": does not open");
  const std::unique_ptr<AVFormatContext*, void (*)(AVFormatContext**)> close_format(&format, avformat_close_input);
  if (avformat_find_stream_info(format, nullptr) < 0) throw std::runtime_error(path + ": no stream info");
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw std::runtime_error(path + ": no video stream");
  const AVStream* stream = format->streams[index];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!codec) throw std::runtime_error(path + ": no decoder");
  AVCodecContext* context = avcodec_alloc_context3(codec);
  const std::unique_ptr<AVCodecContext*, void (*)(AVCodecContext**)> free_context(&context, avcodec_free_context);
  avcodec_parameters_to_context(context, stream->codecpar);
  if (avcodec_open2(context, codec, nullptr) < 0) throw std::runtime_error(path + ": decoder does not open");

  DecodedVideo video;
  video.codec = avcodec_get_name(stream->codecpar->codec_id);
  video.width_px = stream->codecpar->width;
  video.height_px = stream->codecpar->height;
  video.frames_per_s = av_q2d(stream->avg_frame_rate);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* to_rgb = nullptr;
  const auto take = [&] {
    while (avcodec_receive_frame(context, frame) == 0) {
      if (keep.count(video.frames)) {
        to_rgb = sws_getCachedContext(to_rgb, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                      frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr,
                                      nullptr);
        std::vector<std::uint8_t> rgb(static_cast<std::size_t>(frame->width) * frame->height * 3);
        std::uint8_t* planes[1] = {rgb.data()};
        const int strides[1] = {3 * frame->width};
        sws_scale(to_rgb, frame->data, frame->linesize, 0, frame->height, planes, strides);
        video.kept.emplace_back(video.frames, std::move(rgb));
      }
      ++video.frames;
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(context, packet);
      take();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(context, nullptr);
  take();
  sws_freeContext(to_rgb);
  av_frame_free(&frame);
  av_packet_free(&packet);
  return video;
}

}  // namespace herbert::test_support

#include "importers/video/subtitle_ocr.h"

#include <tesseract/baseapi.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "src/model/text.h"
#include "src/model/error.h"

namespace foonkb::video {

namespace {

// Stroke colours of subtitles: near-white, or saturated yellow. HSV as OpenCV has it (H 0..180).
cv::Mat stroke_pixels(const cv::Mat& hsv) {
  cv::Mat white, yellow;
  cv::inRange(hsv, cv::Scalar(0, 0, 175), cv::Scalar(180, 70, 255), white);
  cv::inRange(hsv, cv::Scalar(18, 80, 140), cv::Scalar(40, 255, 255), yellow);
  return white | yellow;
}

}  // namespace

SubtitleBand find_subtitle_band(const cv::Mat& frame, const OcrSettings& settings) {
  SubtitleBand band;
  const int top = static_cast<int>(frame.rows * settings.search_from);
  const cv::Rect region(0, top, frame.cols, frame.rows - top);
  cv::Mat hsv;
  cv::cvtColor(frame(region), hsv, cv::COLOR_BGR2HSV);
  const cv::Mat strokes = stroke_pixels(hsv);
  std::vector<cv::Mat> channels;
  cv::split(hsv, channels);
  cv::Mat outline;
  cv::threshold(channels[2], outline, 70, 255, cv::THRESH_BINARY_INV);
  cv::dilate(outline, outline, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));

  // A glyph is a stroke component of letter size whose rim lies mostly on the dark outline;
  // bright background areas are too big, touch the border, or have no outline around them.
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(strokes, labels, stats, centroids, 8, CV_32S);
  cv::Mat rim = strokes & ~[&] { cv::Mat eroded; cv::erode(strokes, eroded, cv::Mat()); return eroded; }();
  std::vector<int> rim_total(count, 0), rim_dark(count, 0);
  for (int y = 0; y < rim.rows; ++y) {
    const auto* rim_row = rim.ptr<uint8_t>(y);
    const auto* dark_row = outline.ptr<uint8_t>(y);
    const auto* label_row = labels.ptr<int>(y);
    for (int x = 0; x < rim.cols; ++x) {
      if (!rim_row[x]) continue;
      ++rim_total[label_row[x]];
      if (dark_row[x]) ++rim_dark[label_row[x]];
    }
  }
  const int max_height = std::max(12, frame.rows / 8);
  std::vector<uint8_t> keep(count, 0);
  int min_y = region.height, max_y = -1, min_x = region.width, max_x = -1;
  for (int label = 1; label < count; ++label) {
    const int x = stats.at<int>(label, cv::CC_STAT_LEFT), y = stats.at<int>(label, cv::CC_STAT_TOP);
    const int w = stats.at<int>(label, cv::CC_STAT_WIDTH), h = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < 4 || h > max_height || w > frame.cols / 4) continue;
    if (x == 0 || y == 0 || x + w >= region.width || y + h >= region.height) continue;
    if (rim_dark[label] * 10 < rim_total[label] * 7) continue;
    keep[label] = 1;
    ++band.glyphs;
    min_y = std::min(min_y, y), max_y = std::max(max_y, y + h);
    min_x = std::min(min_x, x), max_x = std::max(max_x, x + w);
  }
  if (band.glyphs < settings.min_glyphs) {
    band.glyphs = 0;
    return band;
  }
  const int margin = 8;
  const cv::Rect local = cv::Rect(min_x - margin, min_y - margin, max_x - min_x + 2 * margin, max_y - min_y + 2 * margin) &
                         cv::Rect(0, 0, region.width, region.height);
  band.area = local + region.tl();
  band.mask = cv::Mat::zeros(local.size(), CV_8U);
  for (int y = 0; y < local.height; ++y) {
    const auto* label_row = labels.ptr<int>(y + local.y) + local.x;
    auto* mask_row = band.mask.ptr<uint8_t>(y);
    for (int x = 0; x < local.width; ++x) mask_row[x] = keep[label_row[x]] ? 255 : 0;
  }
  return band;
}

struct SubtitleOcr::Engine {
  explicit Engine(const std::string& language) {
    if (api.Init(nullptr, language.c_str(), tesseract::OEM_LSTM_ONLY) != 0)
      throw Error(ErrorKind::Failed, "Tesseract cannot load language '" + language + "' (install tesseract-ocr-" +
                                         language + ")");
    api.SetPageSegMode(tesseract::PSM_SINGLE_BLOCK);
    api.SetVariable("tessedit_do_invert", "0");  // the mask is always dark text on white
  }
  ~Engine() { api.End(); }
  tesseract::TessBaseAPI api;
};

SubtitleOcr::SubtitleOcr(OcrSettings settings) : settings_(std::move(settings)), language_(settings_.language) {
  if (language_ == "auto") {
    engine_ = std::make_unique<Engine>("eng");
    second_engine_ = std::make_unique<Engine>("jpn");
  } else {
    engine_ = std::make_unique<Engine>(language_);
  }
}

SubtitleOcr::~SubtitleOcr() = default;

std::pair<std::string, int> SubtitleOcr::recognise(Engine& engine, const cv::Mat& page) {
  engine.api.SetImage(page.data, page.cols, page.rows, 1, static_cast<int>(page.step));
  std::unique_ptr<char[]> raw(engine.api.GetUTF8Text());
  ++recognitions_;
  return {raw ? std::string(raw.get()) : "", engine.api.MeanTextConf()};
}

std::string SubtitleOcr::read(const cv::Mat& frame) {
  SubtitleBand band = find_subtitle_band(frame, settings_);
  if (band.glyphs == 0) {
    previous_mask_.release();
    previous_text_.clear();
    return "";
  }
  // Same band, (almost) the same glyph pixels: the same subtitle is still on screen.
  if (!previous_mask_.empty() && previous_area_ == band.area) {
    const double changed = cv::countNonZero(previous_mask_ ^ band.mask);
    if (changed <= 0.03 * cv::countNonZero(band.mask)) {
      ++reuses_;
      return previous_text_;
    }
  }
  // Tesseract wants dark text on a light page with some border around it; a slight blur gives the
  // binary mask back the anti-aliased edges its models were trained on (measurably fewer errors
  // on Japanese than the hard mask, or than upscaling it).
  cv::Mat page, soft;
  cv::GaussianBlur(~band.mask, soft, {3, 3}, 0);
  cv::copyMakeBorder(soft, page, 12, 12, 12, 12, cv::BORDER_CONSTANT, cv::Scalar(255));
  auto [text, confidence] = recognise(*engine_, page);
  if (second_engine_) {
    auto [japanese, japanese_confidence] = recognise(*second_engine_, page);
    if (japanese_confidence > confidence) {
      text = japanese, confidence = japanese_confidence;
      std::swap(engine_, second_engine_);
      language_ = "jpn";
    } else {
      language_ = "eng";
    }
    second_engine_.reset();
  }
  if (confidence < settings_.min_confidence) text.clear();
  // One line of text: line breaks and runs of spaces become one space; spaces that Tesseract
  // puts between CJK characters go away.
  std::u32string cleaned;
  for (char32_t c : to_code_points(text)) {
    const bool space = c == U' ' || c == U'\n' || c == U'\t' || c == U'\r';
    if (space) {
      if (!cleaned.empty() && cleaned.back() != U' ') cleaned.push_back(U' ');
    } else {
      if (!cleaned.empty() && cleaned.back() == U' ' && cleaned.size() >= 2 && is_cjk(c) &&
          is_cjk(cleaned[cleaned.size() - 2]))
        cleaned.pop_back();
      cleaned.push_back(c);
    }
  }
  while (!cleaned.empty() && cleaned.back() == U' ') cleaned.pop_back();
  previous_mask_ = band.mask;
  previous_area_ = band.area;
  previous_text_ = to_utf8(cleaned);
  return previous_text_;
}

}  // namespace foonkb::video

#include "importers/video/scenes.h"

#include <cstdio>

#include "src/model/error.h"

namespace foonkb::video {

const char* scene_kind_name(SceneKind kind) {
  switch (kind) {
    case SceneKind::Cooking: return "cooking";
    case SceneKind::Talk: return "talk";
    case SceneKind::Title: return "title";
  }
  return "cooking";
}

void SceneSplitter::Run::add(double activity, const cv::Mat& thumbnail) {
  // The first sample of a run compares with the previous scene's picture: a cut, not motion.
  if (samples > 0) activity_sum += activity;
  ++samples;
  frames.add(thumbnail);
}

void SceneSplitter::Run::absorb(Run&& later) {
  activity_sum += later.activity_sum;
  samples += later.samples;
  frames.add_all(later.frames);
}

SceneSplitter::SceneSplitter(double step, SceneSettings settings, std::function<void(SceneSpan&&)> on_scene)
    : step_(step), settings_(settings), on_scene_(std::move(on_scene)) {}

void SceneSplitter::push(double seconds, int subtitle_index, double activity, const cv::Mat& thumbnail) {
  if (subtitle_index < 0) {
    if (current_ && current_->subtitle_index < 0) {
      if (activity >= settings_.cut_activity) {
        close(seconds);
        current_ = Run{seconds};
      }
      current_->add(activity, thumbnail);
      return;
    }
    if (!gap_) gap_ = Run{seconds};
    gap_->add(activity, thumbnail);
    if (static_cast<double>(gap_->samples) * step_ >= settings_.min_gap - 1e-9) {
      // Long enough to be a scene of its own: the scene before ends where the pause began.
      if (current_) close(gap_->start);
      current_ = std::move(gap_);
      gap_.reset();
    }
    return;
  }
  if (current_ && current_->subtitle_index == subtitle_index) {
    if (gap_) current_->absorb(std::move(*gap_)), gap_.reset();
    current_->add(activity, thumbnail);
    return;
  }
  double start = seconds;
  std::optional<Run> carried;
  if (current_) {
    if (gap_) current_->absorb(std::move(*gap_));
    close(seconds);
  } else if (gap_) {
    start = gap_->start;  // a short pause at the very beginning opens the first scene
    carried = std::move(gap_);
  }
  gap_.reset();
  current_ = Run{start, subtitle_index};
  if (carried) current_->absorb(std::move(*carried));
  current_->add(activity, thumbnail);
}

void SceneSplitter::finish(double end_seconds) {
  if (gap_) {
    if (current_) current_->absorb(std::move(*gap_));
    else current_ = std::move(gap_);
    gap_.reset();
  }
  if (current_) close(end_seconds);
}

void SceneSplitter::close(double end_seconds) {
  SceneSpan span;
  span.start = first_ ? 0.0 : current_->start;
  span.end = end_seconds;
  span.subtitle_index = current_->subtitle_index;
  span.activity = current_->samples > 1 ? current_->activity_sum / static_cast<double>(current_->samples - 1) : 0;
  span.key_frames = current_->frames.pick(9);
  first_ = false;
  current_.reset();
  on_scene_(std::move(span));
}

void classify_scene(VideoScene& scene, const Lexicon& lexicon, const SceneSettings& settings) {
  scene.actions = scene.subtitle.empty() ? std::vector<TermMatch>{} : lexicon.actions(scene.subtitle);
  scene.objects = scene.subtitle.empty() ? std::vector<TermMatch>{} : lexicon.objects(scene.subtitle);
  char activity[32];
  std::snprintf(activity, sizeof activity, "%.4f", scene.activity);
  if (!scene.subtitle.empty()) {
    if (!scene.actions.empty()) {
      std::string named;
      for (const TermMatch& match : scene.actions) named += (named.empty() ? "" : ", ") + match.name + " (" + match.synonym + ")";
      scene.kind = SceneKind::Cooking, scene.relevant = true;
      scene.reason = "the subtitle names an allowed action: " + named;
    } else {
      scene.kind = SceneKind::Talk, scene.relevant = false;
      scene.reason = "the subtitle names no allowed action";
    }
  } else if (scene.activity >= settings.cooking_activity) {
    scene.kind = SceneKind::Cooking, scene.relevant = true;
    scene.reason = std::string("no subtitle, but the picture moves (activity ") + activity + ")";
  } else {
    scene.kind = SceneKind::Title, scene.relevant = false;
    scene.reason = std::string("no subtitle and a still picture (activity ") + activity + "): title card or pause";
  }
}

void to_json(nlohmann::json& json, const VideoScene& scene) {
  json = {{"index", scene.index},         {"start", scene.start},     {"end", scene.end},
          {"subtitle", scene.subtitle},   {"kind", scene_kind_name(scene.kind)},
          {"relevant", scene.relevant},   {"reason", scene.reason},   {"actions", scene.actions},
          {"objects", scene.objects}, {"activity", scene.activity}, {"grid", scene.grid}};
  if (scene.subtitle_index >= 0) json["subtitle_index"] = scene.subtitle_index;
}

void from_json(const nlohmann::json& json, VideoScene& scene) {
  scene.index = json.at("index").get<int>();
  scene.start = json.at("start").get<double>();
  scene.end = json.at("end").get<double>();
  scene.subtitle = json.at("subtitle").get<std::string>();
  const std::string kind = json.at("kind").get<std::string>();
  if (kind == "cooking") scene.kind = SceneKind::Cooking;
  else if (kind == "talk") scene.kind = SceneKind::Talk;
  else if (kind == "title") scene.kind = SceneKind::Title;
  else throw Error(ErrorKind::BadInput, "unknown scene kind '" + kind + "'", {"", 0, "kind"});
  scene.relevant = json.at("relevant").get<bool>();
  scene.reason = json.value("reason", std::string());
  scene.actions = json.at("actions").get<std::vector<TermMatch>>();
  scene.objects = json.at("objects").get<std::vector<TermMatch>>();
  scene.activity = json.value("activity", 0.0);
  scene.grid = json.value("grid", std::string());
  scene.subtitle_index = json.value("subtitle_index", -1);
}

}  // namespace foonkb::video

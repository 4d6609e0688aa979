#include "app/ui/web/recording.hpp"

#include "app/ui/web/frame_json.hpp"

namespace cellguard::ui::web {

RecordingSink::RecordingSink(Options options)
    : options_(std::move(options)), period_(options_.period_s) {}

void RecordingSink::publish(std::shared_ptr<const UiFrame> frame) {
  if (!frame) return;
  const bool events = !frame->events.empty();
  if (!events && frame->time - last_time_ < period_) return;
  last_time_ = frame->time;
  if (cell_.empty()) {
    nlohmann::json cell = cellMessage(*frame);
    cell["name"] = options_.cell_name;
    cell["robot_margin"] = options_.robot_margin;
    cell["danger_margin"] = options_.danger_margin;
    cell["markers"] = markersJson(options_.markers);
    cell_ = cell.dump();
  }
  nlohmann::json j = frameMessage(*frame);
  nlohmann::json list = nlohmann::json::array();
  for (const perception::Event& e : frame->events) list.push_back(eventJson(e));
  j["events"] = std::move(list);
  frames_.push_back({j.dump(), frame->time, events});
  if (frames_.size() >= options_.max_frames) thin();
}

void RecordingSink::thin() {
  std::vector<Kept> kept;
  bool drop = false;
  for (Kept& k : frames_) {
    if (k.events || !drop) kept.push_back(std::move(k));
    drop = !drop;
  }
  frames_ = std::move(kept);
  period_ *= 2;
}

live::LinkHealth RecordingSink::health() const {
  live::LinkHealth h;
  h.name = "recording";
  h.connected = true;
  h.detail = std::to_string(frames_.size()) + " snapshots kept";
  return h;
}

std::string RecordingSink::document() const {
  std::string out = "{\"cell\":" + (cell_.empty() ? std::string("null") : cell_) + ",\"frames\":[";
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (i) out += ',';
    out += frames_[i].json;
  }
  out += "]}";
  return out;
}

}  // namespace cellguard::ui::web

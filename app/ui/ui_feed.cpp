#include "app/ui/ui_feed.hpp"

#include <algorithm>
#include <iostream>

namespace cellguard::ui {

UiFeed::UiFeed(const config::CellConfig& cell, std::vector<std::unique_ptr<UiSink>> sinks)
    : buttons_(cell.buttons),
      grid_(cell.workspace.grid),
      table_height_(cell.workspace.table_height),
      sinks_(std::move(sinks)) {
  double rate = 0.0;
  for (const auto& s : sinks_) rate = std::max(rate, s->maxRateHz());
  if (rate > 0.0) {
    period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / rate));
  }
}

UiFeed::~UiFeed() { close(); }

void UiFeed::addEvents(const std::vector<perception::Event>& events) {
  if (sinks_.empty()) return;
  pending_.insert(pending_.end(), events.begin(), events.end());
}

void UiFeed::update(const perception::Monitor& monitor, const perception::FrameResult* result,
                    const std::function<UiContext()>& make_context, bool force) {
  if (sinks_.empty()) return;
  if (result) {
    pending_.insert(pending_.end(), result->events.begin(), result->events.end());
    last_result_.clusters = result->clusters;
    last_result_.confirm_requests = result->confirm_requests;
    have_result_ = true;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!force && pending_.empty() && now - last_ < period_) return;
  last_ = now;
  UiContext context = make_context();
  context.events = std::move(pending_);
  pending_.clear();
  context.grid = grid_;
  context.table_height = table_height_;
  std::shared_ptr<UiFrame> frame =
      makeUiFrame(monitor, buttons_, have_result_ ? &last_result_ : nullptr, std::move(context));
  frame->seq = ++seq_;
  std::shared_ptr<const UiFrame> shared = std::move(frame);
  for (auto& s : sinks_) s->publish(shared);
}

std::vector<perception::Command> UiFeed::takeCommands() {
  std::vector<perception::Command> stops;
  for (auto& s : sinks_) {
    for (perception::Command& c : s->takeCommands()) {
      if (c.kind == perception::CommandKind::kStop) {
        stops.push_back(std::move(c));
      } else {
        std::cerr << "monitor: dropped " << perception::toString(c.kind) << " from " << c.source
                  << ": only STOP is taken from a screen\n";
      }
    }
  }
  return stops;
}

std::vector<live::LinkHealth> UiFeed::health() const {
  std::vector<live::LinkHealth> h;
  for (const auto& s : sinks_) h.push_back(s->health());
  return h;
}

void UiFeed::close() {
  for (auto& s : sinks_) s->close();
}

}  // namespace cellguard::ui

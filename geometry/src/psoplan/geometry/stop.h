#pragma once
// Internal: when a long computation must end. One Stop per query, and every planner, search
// loop and the timed judge ask that one: the time limit, a caller's own rule (tests: "stop at
// the Nth question", which shows where and how often they ask, without timing them), later a
// cancel. When it says stop, a loop throws Stopped; the planners and the timed judge catch it
// where they can report status timeout: it never leaves the library. An exception, because the
// loops that ask (a motion's pieces) sit several calls deep under the search that must end, and
// each would otherwise return a "stopped" flag through every caller.
#include <chrono>
#include <functional>
#include <optional>
#include <utility>

namespace psoplan {

struct Stopped {};

class Stop {
 public:
  using Clock = std::chrono::steady_clock;
  Stop() = default;  // never stops
  explicit Stop(std::optional<Clock::time_point> deadline, std::function<bool()> rule = {})
      : deadline_(deadline), rule_(std::move(rule)) {}

  // Can it ever say stop? (Loops skip asking one that cannot.)
  bool active() const { return deadline_ || rule_; }
  // The deadline passed, or the caller's rule says stop.
  bool reached() const { return (deadline_ && Clock::now() >= *deadline_) || (rule_ && rule_()); }
  // reached(): throws Stopped.
  void check() const {
    if (reached()) throw Stopped{};
  }
  const std::optional<Clock::time_point>& deadline() const { return deadline_; }

 private:
  std::optional<Clock::time_point> deadline_;
  std::function<bool()> rule_;
};

// How a long loop asks a Stop: it ticks once per unit of work (a cheap step 1, a costly one
// more), and every `every` units the stop is asked. A Stop that cannot stop costs one branch
// per tick.
class StopPoll {
 public:
  explicit StopPoll(const Stop& stop, unsigned every = 64) : stop_(stop.active() ? &stop : nullptr), every_(every) {}

  void tick(unsigned work = 1) {
    if (!stop_ || (count_ += work) < every_) return;
    count_ = 0;
    stop_->check();
  }

 private:
  const Stop* stop_;
  unsigned every_, count_ = 0;
};

}  // namespace psoplan

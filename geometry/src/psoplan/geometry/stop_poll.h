#pragma once
// Internal: how a long loop honours a time limit. The loop ticks once per unit of work (a
// cheap step 1, a costly one more); every `every` units the stop rule (a deadline, or a test's
// counter) is asked, and when it says stop, Stopped is thrown. The planners and the timed
// judge catch it where they can report status timeout: it never leaves the library. An
// exception, because the loops that poll (a motion's pieces) sit several calls deep under the
// search that must end, and each would otherwise return a "stopped" flag through every caller.
#include <functional>

namespace psoplan {

struct Stopped {};

using StopRule = std::function<bool()>;

class StopPoll {
 public:
  // `stop` empty (or null): never asks, costs one branch per tick.
  explicit StopPoll(const StopRule* stop, unsigned every = 64) : stop_(stop && *stop ? stop : nullptr), every_(every) {}

  void tick(unsigned work = 1) {
    if (!stop_ || (count_ += work) < every_) return;
    count_ = 0;
    if ((*stop_)()) throw Stopped{};
  }

 private:
  const StopRule* stop_;
  unsigned every_, count_ = 0;
};

}  // namespace psoplan

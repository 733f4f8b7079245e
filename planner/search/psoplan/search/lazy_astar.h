#pragma once
// Internal: the one A* loop the planners' searches instantiate (the corners' graph, the true
// disk's tangents, the safe intervals), lazily: an entry in the queue is an offer whose edge is
// tested only when the offer comes up, and most never do. What an entry means, how it is tested
// and what an expansion offers is the search's own (its environment, as libMultiRobotPlanning's
// A* takes one); the queue, the order of entries and when the stop is asked are here, once.
//
// An environment Env provides
//   using Entry = ...;              ordered by Entry::operator> (the cheapest first)
//   OpenQueue<Entry>& open();       its queue (it offers into it)
//   void begin();                   the start's offers
//   Taken take(const Entry&);       what the entry that came up is worth: skip it (stale,
//                                   dominated, its edge blocked: it may offer again, at its cost
//                                   or from another parent), expand it, or the goal is reached
//   void expand(const Entry&);      the entry just taken (Taken::expand): its offers
// and lazy_astar says how the search ended (at the goal, the environment holds the route).
#include <algorithm>
#include <functional>
#include <vector>

#include "psoplan/geometry/stop.h"

namespace psoplan {

// A binary heap of entries, the cheapest on top, over a vector the caller may keep from one
// search to the next (its capacity reused). Entries of equal key come up in the order the heap
// operations give: the same for the same pushes, so a search is deterministic.
template <class Entry>
class OpenQueue {
 public:
  explicit OpenQueue(std::vector<Entry>& storage) : heap_(storage) {}
  bool empty() const { return heap_.empty(); }
  const Entry& top() const { return heap_.front(); }
  void push(const Entry& e) {
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
  }
  Entry pop() {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<Entry>());
    const Entry e = heap_.back();
    heap_.pop_back();
    return e;
  }

 private:
  std::vector<Entry>& heap_;
};

enum class Taken { skip, expand, goal };

// How a search ended: at the goal, with nothing left to take, or told to stop (by `stop`, or by
// a Stopped that the environment's own loops throw, such as a motion's pieces polled deep inside
// an expansion: caught here, the one place every search ends).
enum class SearchEnd { goal, exhausted, stopped };

// How often the loop asks the stop: on the first pop and every 16th (a pop may test a few
// segments exactly, or build a circle's partner list: tens of microseconds on a large map), so
// a limit already passed stops a search at once.
inline constexpr unsigned kPopsPerStopQuestion = 16;

template <class Env>
SearchEnd lazy_astar(Env& env, const Stop& stop) {
  try {
    OpenQueue<typename Env::Entry>& open = env.open();
    env.begin();
    for (unsigned pops = 0; !open.empty(); ++pops) {
      if (stop.active() && pops % kPopsPerStopQuestion == 0) stop.check();
      const typename Env::Entry e = open.pop();
      switch (env.take(e)) {
        case Taken::skip:
          continue;
        case Taken::goal:
          return SearchEnd::goal;
        case Taken::expand:
          env.expand(e);
      }
    }
    return SearchEnd::exhausted;
  } catch (const Stopped&) {
    return SearchEnd::stopped;
  }
}

}  // namespace psoplan

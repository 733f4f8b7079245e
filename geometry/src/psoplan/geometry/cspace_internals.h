#pragma once
// Internal: what the layer above reaches of a C-space beyond its public interface (the planners'
// search, planner/search/): its exact segment test with a search's hints, its pieces' edge grids,
// and slots for the caches a search keeps per C-space (its graphs), which live as long as the
// C-space does. Geometry holds them without naming their types: what the world is stays apart
// from how a search walks it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "psoplan/geometry/configuration_space.h"

namespace psoplan {

struct DiskCircle;  // disk_circles.h
namespace detail {
struct PieceEdges;  // path_validator.h
}

// Cells a segment test tries first (a search's recent blockers: most segments from one point
// are blocked by the same few cells near it), and after a blocked answer, which cell blocked.
struct CellsFirst {
  const std::uint32_t* cells = nullptr;  // indices into cells()
  std::size_t count = 0;
  bool found = false;         // out: a cell blocked (not a seam)
  std::uint32_t blocker = 0;  // out: that cell
  std::size_t blocker_at = 0; // out: its place in `cells`, or count when found through the index
};

// ConfigurationSpace::segment_free, the same answer, with two more arguments: `round`, a circle
// whose own material is skipped (the caller vouches that ab lies in the circle's cone and
// outside it: an arc's piece), and `first` (or nullptr). It stays valid when the C-space is
// moved (it holds the C-space's contents, not the object).
using ExactSegmentTest = std::function<bool(Point a, Point b, const DiskCircle* round, CellsFirst* first)>;
ExactSegmentTest exact_segment_test(const ConfigurationSpace& cs);

// cells()[cell]'s edge grid when its piece has many vertices, else nullptr.
const detail::PieceEdges* piece_edges(const ConfigurationSpace& cs, std::size_t cell);

// Per corner (cs.corners()): does it lie on (or at a vertex of) the cells of two obstacles? A
// path through the touching point (a point robot between obstacles that touch, a seam between
// two that share an edge) may bend there in any direction.
std::vector<char> touching_corners(const ConfigurationSpace& cs);

// A prepared world's byte form of lists of ids (counts as uint64, ids as uint32, host order), and
// back: std::invalid_argument for malformed bytes, its message beginning with `what`.
std::string id_lists_bytes(const std::vector<std::vector<std::uint32_t>>& lists);
std::vector<std::vector<std::uint32_t>> id_lists_from_bytes(std::string_view bytes, const char* what);

// The cache of type T and `key` kept for cs: made by `make` on first use (once, thread-safe:
// other threads wait for it), then the same object for the C-space's lifetime.
std::shared_ptr<void> cspace_cache(const ConfigurationSpace& cs, std::type_index type, int key,
                                   const std::function<std::shared_ptr<void>()>& make);
template <class T, class Make>
T& cspace_cache(const ConfigurationSpace& cs, int key, Make make) {
  const std::shared_ptr<void> slot =
      cspace_cache(cs, typeid(T), key, [&make]() -> std::shared_ptr<void> { return std::shared_ptr<T>(make()); });
  return *static_cast<T*>(slot.get());
}

}  // namespace psoplan

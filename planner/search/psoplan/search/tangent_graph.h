#pragma once
// Internal: the true disk's visibility graph over the certified circles of disk_circles.h, for
// the visibility planner's search (disk_route.h). Partner lists are looked at region by region;
// a tangent's segment is tested exactly on its first use and kept (thread-safe; no answer
// depends on what was computed before).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "psoplan/geometry/cspace_internals.h"
#include "psoplan/geometry/disk_circles.h"

namespace psoplan {

class RecentBlockers;  // graphs.h

class TangentGraph {
 public:
  // segment_free: the C-space's exact test (model disk), exact_segment_test(cs).
  TangentGraph(std::vector<DiskCircle> circles, ExactSegmentTest segment_free);
  ~TangentGraph();
  TangentGraph(const TangentGraph&) = delete;
  TangentGraph& operator=(const TangentGraph&) = delete;

  std::size_t size() const;
  const DiskCircle& circle(std::size_t i) const;
  // Is any circle tight (DiskCircle::tight)? Its doors exactly 2r wide are searched through its
  // contacts (a zero-length tangent, arcs with a piece on the door's line, tangents along it).
  bool tight() const;
  // Is any circle unresolved (DiskCircle::unresolved)? Then a search on these circles may miss a
  // passage a hair wider than 2r, and its route is not proven the shortest.
  bool unresolved() const;

  // Partners of (circle i, side): packed as (j << 1) | (side_j > 0), tangent at both ends,
  // ascending. Computed on each call (tests, and prepare's budget): a search looks at them
  // region by region instead.
  std::vector<std::uint32_t> partners(std::size_t i, int side) const;
  // Exact, kept: is the rounded tangent segment from (i, side) to `partner` (packed; a tangent
  // there) free? When it is tested now, `recent`'s cells are tried first (the same answer).
  bool visible(std::size_t i, int side, std::uint32_t partner, RecentBlockers* recent = nullptr) const;
  // What is known of the tangent from (i, side) to `partner` (packed): free or blocked (an
  // earlier visible()), absent (an earlier note_absent()), or nothing yet. A search skips the
  // blocked and the absent without computing them.
  enum class Known : std::uint8_t { nothing, free, blocked, absent };
  Known known(std::size_t i, int side, std::uint32_t partner) const;
  // tangent() found no tangent from (i, side) to `partner` (kept, so that later searches need
  // not compute it again).
  void note_absent(std::size_t i, int side, std::uint32_t partner) const;

  // The circles by region: a tree over their centres (the leaves: cells of a uniform grid of
  // about 16 circles, none empty), so a search can look at a list's partners a region at a time,
  // those whose bound comes up, and skip the rest (most of a large field).
  static constexpr std::uint32_t kNoRegion = 0xffffffffu;
  struct Region {
    Box disks;               // holds every grown circle of the region (rounded outwards)
    Box centres;             // the centres' box
    double max_grown = 0;    // the largest grown radius in it
    std::uint32_t child[4] = {kNoRegion, kNoRegion, kNoRegion, kNoRegion};
    std::uint32_t first = 0, count = 0;  // a leaf (count > 0): region_circles()[first, first + count)
    std::uint32_t leaf_from = 0, leaf_to = 0;  // the leaves under it: numbers [leaf_from, leaf_to)
    // The convex ring (refuses_tangent) every circle in it belongs to, or kNoRegion
    std::uint32_t ring = kNoRegion;
    bool leaf() const { return count > 0; }
  };
  // The partners of (i, side) as partners() gives them, kept, from the kFlatAfter-th call on
  // (a list a batch's searches expand again and again) when the regions that may hold them hold
  // at most kFlatCandidates circles: a search then offers them at once. Otherwise nullptr: the
  // list is searched region by region.
  static constexpr std::size_t kFlatCandidates = 4096;
  static constexpr unsigned kFlatAfter = 3;
  const std::vector<std::uint32_t>* flat_partners(std::size_t i, int side) const;
  // The root is regions()[0]; no region when the graph has no circle.
  const std::vector<Region>& regions() const;
  // The leaves' circles, each leaf's ascending.
  const std::vector<std::uint32_t>& region_circles() const;
  // May region r hold a partner of (i, side)? False only when every centre in it lies too far
  // outside the wedge where i's tangents can end (i's exposed cone, turned towards `side`), or
  // every circle in it is one refuses_tangent(i, .) refuses.
  bool may_hold_partners(std::size_t i, int side, const Region& r) const;
  // Proven: tangent() finds no tangent from circle i to circle j, on any sides. True only when
  // both are vertices of one convex ring of circles (the circles of a convex polygon's vertices,
  // in order, each cone turning on from the one before, once round: their cones tile the
  // directions) and not neighbours on it, and the ring's cones are all wide and its circles
  // large enough that tangent()'s slack cannot join them (tangent_graph.cpp, ConvexRings). A
  // search then skips j (and a region of such circles) without computing the tangent.
  bool refuses_tangent(std::size_t i, std::size_t j) const;
  // known() for every partner in a leaf region at once: element 2 k + (side_j > 0) is what is
  // known of the tangent to its k-th circle (a Known, as a byte), or nullptr while nothing is.
  const std::atomic<std::uint8_t>* known_in_leaf(std::size_t i, int side, const Region& leaf) const;

  // The free tangents of a partner list, all known (a prepared world: every tangent tested once,
  // when it was prepared), in the list's order, each with the tangent partners(i, side) and
  // tangent() give, bit for bit. A search then never offers a blocked one, nor tests one.
  struct FreeTangent {
    std::uint32_t partner;  // packed as in partners()
    Tangent tangent;
  };
  // nullptr until adopt_free_partners.
  const std::vector<FreeTangent>* free_tangents(std::size_t i, int side) const;
  // Tests every tangent of every partner list exactly (on `threads` threads): per list
  // 2 i + (side > 0), the free partners, ascending.
  std::vector<std::vector<std::uint32_t>> free_partner_ids(unsigned threads) const;
  // Takes free_partner_ids' answer (of this graph, or of one made from the same C-space, as a
  // prepared world keeps it), before the graph's first search. Throws std::invalid_argument
  // when it cannot be that: a list too many or too few, ids not ascending or no tangent.
  void adopt_free_partners(const std::vector<std::vector<std::uint32_t>>& free);

  // A tangent between circle i, touched in direction `dir` (from its centre), and a point `end`
  // (the start or the goal: before the circle when `end_first`), when it runs along a door's
  // line: `end` exactly on the line of i's contact there. Then it is tested as a route along it is
  // made: from `end` to a double exactly on the line a little beyond the contact. nullopt: it is
  // not along a door's line (the caller tests the rounded tangent as usual).
  std::optional<bool> point_tangent_along_door(std::size_t i, int side, Point dir, Point end, bool end_first) const;
  // Is the arc free (exactly, as the circumscribed polyline with half-angle <= h that stands
  // for it)? Kept per circle when the whole exposed arc is free.
  bool arc_free(std::size_t i, int side, double from, double swept) const;
  // Exact: is ab, a piece of a polyline circumscribing an arc round circle i (both ends in its
  // cone), free? On grown circles the circle's own material is skipped: from a point in the
  // cone its nearest point is the vertex, and the piece keeps the inflation's margin beyond r
  // (far above rounding). On true circles (no margin) the whole test runs.
  bool arc_piece_free(std::size_t i, Point a, Point b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace psoplan

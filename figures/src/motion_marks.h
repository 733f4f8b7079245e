// Internal: what the figures of moving scenes mark on the plot beside the shapes: each moving
// obstacle's course through its keys and a timed path's stops, labelled with their times, the
// labels placed where they cover no obstacle, line or other label (issue 32, item 18).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "svg_drawing.h"

namespace psoplan::svg_drawing {

// Where labels may go on a plot: inside it, over no obstacle drawn, no line, no label already
// placed. The tests are in doubles: a figure's layout, not a decision about the world.
class LabelPlacer {
 public:
  explicit LabelPlacer(const Canvas& c) : c_(c) {}
  void avoid(const Obstacle& world_shape);
  void avoid_line(const std::vector<Point>& world_points);
  void avoid(const PageRect& r) { taken_.push_back(r); }
  // The first place beside the anchor (page px) where the text fits, taken; none when none does.
  struct Placed {
    double x, baseline;
    bool end_anchor;
    std::optional<Point> leader;  // where a line from the anchor meets the text's box, when it is away
  };
  std::optional<Placed> place(const std::string& text, double ax, double ay, double font);

 private:
  bool is_free(const PageRect& r) const;
  struct PageRing {
    std::vector<Point> page;
    PageRect box;
  };
  struct Disc {
    Point centre;
    double radius;
  };
  const Canvas& c_;
  std::vector<std::vector<PageRing>> shapes_;  // each polygon's rings (even-odd inside)
  std::vector<Disc> discs_;
  std::vector<std::vector<Point>> lines_;  // page points
  std::vector<PageRect> taken_;
};

// A place held from `from` to `to` (one time when equal): a motion key, a wait of a path.
struct Stop {
  Point at;
  double from, to;
};
// The distinct places of a track (world points with times) in order, a run at one place as one stop.
std::vector<Stop> stops_of(const TimedPath& track);
// "8 s", or "0-2.06 s" for a stop held over a time (4 significant digits).
std::string stop_label(const Stop& s);

// The course of each moving obstacle: its reference point (the centre of its shape's box) through
// its keys, dashed, a dot at each stop and its time beside it where there is room. Returns how
// many stops went unlabelled.
std::size_t draw_courses(std::ostringstream& o, const Canvas& c, const World& w, const Colours& k, LabelPlacer& placer);

// What a moving scene's figure draws besides its static obstacles and endpoints, for its labels
// to avoid: the shapes (movers where drawn, the robot disk) and the lines (paths); and the timed
// paths whose stops it labels, each in its colour.
struct MarkedScene {
  std::vector<Obstacle> shapes;
  std::vector<std::vector<Point>> lines;
  std::vector<std::pair<const TimedPath*, const char*>> timed;
  void add_disk(Point centre, double radius) {
    Obstacle o;
    o.kind = Obstacle::Kind::circle;
    o.circle = {centre, radius};
    shapes.push_back(o);
  }
};
// The movers' courses and every time label of the figure, labels last, over nothing else drawn
// (the static obstacles, the endpoints and their labels, the scene's shapes and lines); a warning
// when some found no room.
void draw_motion_marks(std::ostringstream& o, const Canvas& c, const Figure& page, const Colours& k, const MarkedScene& scene,
                       std::vector<std::string>* warnings);

}  // namespace psoplan::svg_drawing

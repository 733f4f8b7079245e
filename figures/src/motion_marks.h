// Internal: what the figures of moving scenes mark on the plot beside the shapes: each moving
// obstacle's course through its keys and a timed path's stops, labelled with their times, the
// labels placed where they cover no obstacle, line or other label (issue 32, item 18).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "svg_drawing.h"

namespace psoplan::svg_drawing {

// Where labels may go on a plot: inside it, over no obstacle drawn, no line, no label already
// placed. The tests are in doubles: a figure's layout, not a decision about the world.
class LabelPlacer {
 public:
  explicit LabelPlacer(const Canvas& c);
  void avoid(const Obstacle& world_shape);
  void avoid_line(const std::vector<Point>& world_points);
  void avoid(const PageRect& r);
  bool take_if_free(const PageRect& r);  // taken when nothing is there
  // The first place beside the anchor (page px) where the text fits, taken; none when none does.
  struct Placed {
    double x, baseline;
    bool end_anchor;
    std::optional<Point> leader;  // where a line from the anchor meets the text's box, when it is away
  };
  std::optional<Placed> place(const std::string& text, double ax, double ay, double font);

 private:
  // What is drawn, in page px, filed by the cells of a grid over the plot (what lies beyond it in
  // the border cells) so that a test looks at what is near: a polygon of a million edges, a
  // course of 100,000 keys cost what is near the label, not all of it.
  struct Segment {
    Point a, b;
    int shape;  // the polygon it bounds (even-odd inside), or -1: a line
  };
  struct Disc {
    Point centre;
    double radius;
  };
  enum class Kind : unsigned char { segment, rect, disc };
  struct Item {
    Kind kind;
    std::uint32_t index;
  };
  void file(Item item, const PageRect& box);
  int column(double x) const;
  int row(double y) const;
  bool is_free(const PageRect& r) const;
  bool crosses_no_rect(Point a, Point b) const;  // but those holding a (the anchor's own dot)
  void add_segment(Point a, Point b, int shape);
  bool inside_a_shape(Point p) const;  // even-odd over each polygon's edges to its right

  const Canvas& c_;
  int columns_, rows_;
  std::vector<std::vector<Item>> cells_;
  std::vector<Segment> segments_;
  std::vector<PageRect> rects_;
  std::vector<Disc> discs_;
  int shapes_ = 0;
  mutable std::vector<std::uint32_t> seen_;  // per segment: the last query that looked at it
  mutable std::uint32_t query_ = 0;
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
// The places of "SP" and "GP" are chosen too (over nothing drawn, when one of endpoint_label_places
// is free), into `endpoints` for render_page.
void draw_motion_marks(std::ostringstream& o, const Canvas& c, const Figure& page, const Colours& k, const MarkedScene& scene,
                       std::vector<std::string>* warnings, EndpointLabels* endpoints);

}  // namespace psoplan::svg_drawing

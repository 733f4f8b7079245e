#include "psoplan/io/batch_input.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"

namespace psoplan {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

bool number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && acceptable_magnitude(v);
}

// The value of a numeric column, or the command line's; "" when it is fine, else the fault.
std::string read_number(const std::vector<std::string>& fields, const std::map<std::string, std::size_t>& col,
                        const std::string& name, double& target) {
  const std::string& text = fields[col.at(name)];
  if (number(text, target)) return "";
  return name + ": \"" + text + "\" is not a finite number of magnitude at most 1e150";
}

// One data row (`row` counts data rows from 1) into `item`; a fault goes into item.error.
void read_row(const std::vector<std::string>& f, const std::vector<std::string>& header,
              std::map<std::string, std::size_t>& col, const fs::path& folder,
              const FileOverrides& o, const std::string& obstacles_file, BatchItem& item) {
  static const std::vector<std::string> known{"obstacles", "start_x", "start_y", "goal_x", "goal_y",
                                              "radius", "xmin", "ymin", "xmax", "ymax"};
  for (std::size_t i = 0; i < header.size() && i < f.size(); ++i)
    if (std::find(known.begin(), known.end(), header[i]) == known.end()) item.columns.emplace_back(header[i], f[i]);
  if (f.size() != header.size()) {
    item.error = item.id + ": expected " + std::to_string(header.size()) + " fields, found " + std::to_string(f.size());
    return;
  }
  item.obstacles = obstacles_file.empty() ? (folder / f[col["obstacles"]]).lexically_normal().string()
                                          : fs::path(obstacles_file).lexically_normal().string();
  std::string fault;
  auto take = [&](const char* name, double& target, bool given) {
    if (fault.empty() && !given) fault = read_number(f, col, name, target);
  };
  take("start_x", item.start.x, bool(o.start));
  take("start_y", item.start.y, bool(o.start));
  take("goal_x", item.goal.x, bool(o.goal));
  take("goal_y", item.goal.y, bool(o.goal));
  take("radius", item.radius, bool(o.robot_radius));
  if (o.start) item.start = *o.start;
  if (o.goal) item.goal = *o.goal;
  if (o.robot_radius) item.radius = *o.robot_radius;
  if (fault.empty() && !(item.radius >= 0)) fault = "radius: must be >= 0";
  const bool bounds_given = col.count("xmin") && !(f[col["xmin"]].empty() && f[col["ymin"]].empty() &&
                                                   f[col["xmax"]].empty() && f[col["ymax"]].empty());
  if (fault.empty() && bounds_given) {
    Box b;
    take("xmin", b.xmin, false);
    take("ymin", b.ymin, false);
    take("xmax", b.xmax, false);
    take("ymax", b.ymax, false);
    if (fault.empty() && !(b.xmin < b.xmax && b.ymin < b.ymax))
      fault = "bounds: expected xmin < xmax and ymin < ymax";
    item.bounds = b;
  }
  if (!fault.empty()) item.error = item.id + ": " + fault;
  item.parsed = fault.empty();
}

void expand_csv(const std::string& path, const FileOverrides& o, const std::string& obstacles_file,
                const BatchInputNames& names, std::vector<BatchItem>& items) {
  std::istringstream in(read_text_file(path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty queries file");
  const std::vector<std::string> header = split_csv_line(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  if (!obstacles_file.empty() && col.count("obstacles"))
    throw InputError(path + ": header: has an \"obstacles\" column, and " + names.obstacles_file + " " +
                     obstacles_file + " stands in for it: give one of them (leave out " + names.obstacles_file +
                     ", or the column)");
  // a column the command line gives may be left out
  const std::vector<std::pair<const char*, bool>> required{
      {"obstacles", !obstacles_file.empty()}, {"start_x", bool(o.start)}, {"start_y", bool(o.start)},
      {"goal_x", bool(o.goal)}, {"goal_y", bool(o.goal)}, {"radius", bool(o.robot_radius)}};
  for (const auto& [name, given] : required)
    if (!given && !col.count(name))
      throw InputError(path + ": header: missing column \"" + name +
                       "\" (need obstacles,start_x,start_y,goal_x,goal_y,radius; " + names.obstacles_file + ", " +
                       names.start + ", " + names.goal + " and " + names.robot_radius +
                       " may stand in for their columns)");
  const int bound_columns = int(col.count("xmin") + col.count("ymin") + col.count("xmax") + col.count("ymax"));
  if (bound_columns != 0 && bound_columns != 4)
    throw InputError(path + ": header: bounds need all four columns xmin,ymin,xmax,ymax");
  const fs::path folder = fs::path(path).parent_path();
  const std::string stem = fs::path(path).stem().string();
  for (std::size_t row = 1; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines are not rows
    BatchItem item;
    item.id = path + ":" + std::to_string(row);
    item.name = stem + "-" + std::to_string(row);
    item.row_text = line;
    read_row(split_csv_line(line), header, col, folder, o, obstacles_file, item);
    items.push_back(item);
    ++row;
  }
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

BatchItem file_item(const std::string& path) {
  BatchItem item;
  item.id = item.scenario = path;
  item.name = fs::path(path).stem().string();
  return item;
}

// A file name any file system takes: letters, digits and . - _ only, no leading dot.
std::string safe_name(const std::string& name) {
  std::string s;
  for (char c : name) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  while (!s.empty() && s.front() == '.') s.erase(s.begin());
  return s.empty() ? "item" : s;
}

// Output names unique over the whole input (so shards agree): a repeated name gets _2, _3, ...
void assign_unique_names(std::vector<BatchItem>& items) {
  std::set<std::string> used;
  for (BatchItem& item : items) {
    const std::string base = safe_name(item.name);
    std::string name = base;
    for (int k = 2; used.count(name); ++k) name = base + "_" + std::to_string(k);
    used.insert(name);
    item.name = name;
  }
}

// The obstacles file stands in for a queries CSV's column: with no CSV among the inputs it would be
// ignored, and a file it cannot read would make every row bad input.
void check_obstacles_file(const std::vector<std::string>& inputs, const std::string& obstacles_file,
                          const std::string& name) {
  if (std::none_of(inputs.begin(), inputs.end(), [](const std::string& f) { return ends_with(f, ".csv"); }))
    throw InputError(name + " " + obstacles_file +
                     ": it stands in for a queries CSV's obstacles column, and no input is a *.csv");
  try {
    read_text_file(obstacles_file);
  } catch (const InputError& e) {
    throw InputError(name + " " + e.what());
  }
}

}  // namespace

std::vector<BatchItem> expand_batch_inputs(const std::vector<std::string>& inputs,
                                           const FileOverrides& overrides,
                                           const std::string& obstacles_file, const BatchInputNames& names) {
  if (!obstacles_file.empty()) check_obstacles_file(inputs, obstacles_file, names.obstacles_file);
  std::vector<BatchItem> items;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(input, ec))
        if (e.is_regular_file() && e.path().extension() == ".json")
          files.push_back(e.path().lexically_normal().string());
      std::sort(files.begin(), files.end());
      for (const std::string& f : files) items.push_back(file_item(f));
    } else if (ends_with(input, ".csv")) {
      expand_csv(input, overrides, obstacles_file, names, items);
    } else {
      items.push_back(file_item(input));
    }
  }
  for (std::size_t i = 0; i < items.size(); ++i) items[i].index = i;
  assign_unique_names(items);
  return items;
}

}  // namespace psoplan

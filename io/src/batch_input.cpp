#include "psoplan/io/batch_input.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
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

void expand_csv(const std::string& path, std::vector<BatchItem>& items) {
  std::istringstream in(read_text_file(path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty queries file");
  const std::vector<std::string> header = split_csv_line(line);
  static const char* required[] = {"obstacles", "start_x", "start_y", "goal_x", "goal_y", "radius"};
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* r : required)
    if (!col.count(r))
      throw InputError(path + ": header: missing column \"" + r +
                       "\" (need obstacles,start_x,start_y,goal_x,goal_y,radius)");
  const fs::path folder = fs::path(path).parent_path();
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> f = split_csv_line(line);
    BatchItem item;
    item.id = path + ":" + std::to_string(row);
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i)
      if (std::find(std::begin(required), std::end(required), header[i]) == std::end(required))
        item.columns.emplace_back(header[i], f[i]);
    if (f.size() != header.size()) {
      item.error = item.id + ": expected " + std::to_string(header.size()) + " fields, found " +
                   std::to_string(f.size());
    } else {
      item.obstacles = (folder / f[col["obstacles"]]).lexically_normal().string();
      double* targets[] = {&item.start.x, &item.start.y, &item.goal.x, &item.goal.y, &item.radius};
      for (int k = 0; k < 5 && item.error.empty(); ++k)
        if (!number(f[col[required[k + 1]]], *targets[k]))
          item.error = item.id + ": " + required[k + 1] + ": \"" + f[col[required[k + 1]]] +
                       "\" is not a finite number of magnitude at most 1e150";
      if (item.error.empty() && !(item.radius >= 0)) item.error = item.id + ": radius: must be >= 0";
    }
    items.push_back(item);
  }
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<BatchItem> expand_batch_inputs(const std::vector<std::string>& inputs) {
  std::vector<BatchItem> items;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(input, ec))
        if (e.is_regular_file() && e.path().extension() == ".json")
          files.push_back(e.path().lexically_normal().string());
      std::sort(files.begin(), files.end());
      for (const std::string& f : files) {
        BatchItem item;
        item.id = item.scenario = f;
        items.push_back(item);
      }
    } else if (ends_with(input, ".csv")) {
      expand_csv(input, items);
    } else {
      BatchItem item;
      item.id = item.scenario = input;
      items.push_back(item);
    }
  }
  for (std::size_t i = 0; i < items.size(); ++i) items[i].index = i;
  return items;
}

}  // namespace psoplan

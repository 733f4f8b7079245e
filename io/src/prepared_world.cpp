#include "psoplan/io/prepared_world.h"

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "psoplan/geometry/fnv1a.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/search/graphs.h"

namespace psoplan {
namespace {

constexpr char kMagic[] = "psoplan prepared world\n";
constexpr std::size_t kMagicSize = sizeof kMagic - 1;

// What the header says besides the magic: written and read field by field, host byte order
// (a byte-order mark refuses a file from a machine of the other order).
struct Header {
  std::uint32_t byte_order = 0x01020304;
  std::uint32_t version = kPreparedWorldVersion;
  std::uint64_t fingerprint = 0;
  double radius = 0;
  std::int64_t disk_sides = 0;
  std::int32_t model = 0;
  std::int32_t bounded = 0;
  double bounds[4] = {0, 0, 0, 0};
  std::uint64_t obstacles = 0;
  std::uint64_t payload_size = 0;
  std::uint64_t checksum = 0;  // FNV-1a 64 of the whole file, this field as 0
};

constexpr std::size_t kHeadSize = kMagicSize + sizeof(Header);
constexpr std::size_t kChecksumAt = kMagicSize + offsetof(Header, checksum);

// The file's checksum: `head` (the magic and the header) with the checksum field as 0, then the rest.
void add_head(Fnv1a64& h, std::string_view head) {
  std::string copy(head.substr(0, kHeadSize));
  std::memset(copy.data() + kChecksumAt, 0, sizeof(std::uint64_t));
  h.add_text(copy);
}

std::uint64_t file_checksum(std::string_view bytes) {
  Fnv1a64 h;
  add_head(h, bytes);
  h.add_text(bytes.substr(kHeadSize));
  return h.value();
}

Header header_of(const World& w) {
  Header h;
  const WorldOptions& o = w.options();
  h.fingerprint = w.fingerprint();
  h.radius = o.robot_radius;
  h.disk_sides = o.disk_sides;
  h.model = static_cast<std::int32_t>(o.cspace);
  h.bounded = o.bounds.has_value();
  if (o.bounds) {
    h.bounds[0] = o.bounds->xmin, h.bounds[1] = o.bounds->ymin;
    h.bounds[2] = o.bounds->xmax, h.bounds[3] = o.bounds->ymax;
  }
  h.obstacles = w.obstacles().size();
  return h;
}

std::string number(double v) {  // the shortest form that reads back as v
  for (int digits = 1;; ++digits) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    if (digits == 17 || std::stod(s.str()) == v) return s.str();
  }
}

// One fingerprint per obstacle (its kind and coordinates bit for bit), stored after the header:
// they name the first obstacle that differs.
std::vector<std::uint64_t> obstacle_fingerprints(const World& w) {
  std::vector<std::uint64_t> out;
  for (const Obstacle& ob : w.obstacles()) out.push_back(obstacle_fingerprint(ob));
  return out;
}

// Which of the world's inputs differ, in words ("" when none does): the obstacles first (a
// file made for another map differs in them above all), then the options.
std::string difference(const Header& file, const std::vector<std::uint64_t>& file_obstacles, const World& world,
                       const std::string& cspace_name) {
  const Header here = header_of(world);
  if (file.obstacles != here.obstacles)
    return "made from " + std::to_string(file.obstacles) + " obstacles, this world has " + std::to_string(here.obstacles);
  const std::vector<std::uint64_t> obstacles = obstacle_fingerprints(world);
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (file_obstacles[i] != obstacles[i])
      return "made from other obstacles: this world's " + world.describe_obstacle(i) + " is not the file's";
  if (file.radius != here.radius) return "made for radius " + number(file.radius) + ", this world's is " + number(here.radius);
  if (file.disk_sides != here.disk_sides)
    return "made with " + std::to_string(file.disk_sides) + " disk sides, this world has " + std::to_string(here.disk_sides);
  if (file.model != here.model)
    return "made for " + cspace_name + " " + to_string(static_cast<CSpaceModel>(file.model)) + ", this world's is " +
           to_string(static_cast<CSpaceModel>(here.model));
  if (file.bounded != here.bounded || std::memcmp(file.bounds, here.bounds, sizeof file.bounds) != 0)
    return "made for other bounds";
  if (file.fingerprint != here.fingerprint) return "made from another world (its fingerprint differs)";
  return "";
}

}  // namespace

std::string prepared_world_bytes(const World& world) {
  const std::vector<std::uint64_t> obstacles = obstacle_fingerprints(world);
  const std::string cells = world.cspace().cells_bytes();
  const std::uint64_t cells_size = cells.size();
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const std::string payload = std::string(reinterpret_cast<const char*>(obstacles.data()), obstacles.size() * 8) +
                              std::string(reinterpret_cast<const char*>(&cells_size), 8) + cells +
                              prepared_tangents_bytes(world.cspace(), threads);
  Header h = header_of(world);
  h.payload_size = payload.size();
  std::string out(kMagic, kMagicSize);
  out.append(reinterpret_cast<const char*>(&h), sizeof h);
  out += payload;
  h.checksum = file_checksum(out);
  std::memcpy(out.data() + kChecksumAt, &h.checksum, sizeof h.checksum);
  return out;
}

void write_prepared_world(const World& world, const std::string& path) {
  write_files_atomically({{path, prepared_world_bytes(world)}});
}

namespace {

InputError fault(const std::string& name, const std::string& element, const std::string& what) {
  return InputError(name + ": " + element + ": " + what);
}

InputError damaged(const std::string& name) { return fault(name, "file", "checksum mismatch (the file is damaged)"); }

// The header of `bytes` (which may hold the header alone), checked.
Header read_header(const std::string& bytes, const std::string& name) {
  if (bytes.compare(0, kMagicSize, kMagic) != 0)
    throw fault(name, "header", "not a psoplan prepared world (make one with psoplan prepare)");
  Header h;
  if (bytes.size() < kHeadSize) throw fault(name, "header", "truncated");
  std::memcpy(&h, bytes.data() + kMagicSize, sizeof h);
  if (h.byte_order == __builtin_bswap32(Header{}.byte_order))
    throw fault(name, "header", "written on a machine of the other byte order");
  if (h.byte_order != Header{}.byte_order) throw damaged(name);  // (the checksum covers it)
  if (h.version != kPreparedWorldVersion)
    throw fault(name, "version", std::to_string(h.version) + ", this psoplan reads version " +
                                     std::to_string(kPreparedWorldVersion) +
                                     " (made by another psoplan, or damaged: prepare the world again)");
  return h;
}

// The size and checksum of the whole file against its header.
void check_whole(const Header& h, std::uint64_t size, std::uint64_t checksum, const std::string& name) {
  if (size - kHeadSize != h.payload_size)
    throw fault(name, "payload", std::to_string(size - kHeadSize) + " bytes, the header says " +
                                     std::to_string(h.payload_size) + " (the file is truncated or damaged)");
  if (checksum != h.checksum) throw damaged(name);
}

}  // namespace

std::uint64_t prepared_world_fingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file: " + std::strerror(errno));
  std::string head(kHeadSize, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const Header h = read_header(head, path);
  Fnv1a64 sum;  // the whole file, a block at a time
  add_head(sum, head);
  std::uint64_t size = head.size();
  std::vector<char> block(1 << 20);
  while (in.read(block.data(), static_cast<std::streamsize>(block.size())) || in.gcount() > 0) {
    sum.add_bytes(block.data(), static_cast<std::size_t>(in.gcount()));
    size += static_cast<std::uint64_t>(in.gcount());
  }
  if (in.bad()) throw InputError(path + ": cannot read file: read error");
  check_whole(h, size, sum.value(), path);
  return h.fingerprint;
}

void load_prepared_world_bytes(World& world, const std::string& bytes, const std::string& name,
                                const std::string& cspace_name) {
  auto fault = [&](const std::string& element, const std::string& what) { return psoplan::fault(name, element, what); };
  const Header h = read_header(bytes, name);
  const std::size_t start = kHeadSize;
  check_whole(h, bytes.size(), file_checksum(bytes), name);
  const std::size_t table = h.obstacles * sizeof(std::uint64_t);  // the obstacles' fingerprints
  if (h.obstacles > h.payload_size / sizeof(std::uint64_t))
    throw fault("payload", "shorter than its table of " + std::to_string(h.obstacles) + " obstacles (the file is damaged)");
  std::vector<std::uint64_t> obstacles(h.obstacles);
  std::memcpy(obstacles.data(), bytes.data() + start, table);
  const std::string differs = difference(h, obstacles, world, cspace_name);
  if (!differs.empty()) throw fault("world", differs + "; prepare it again for this world");
  const std::string_view rest = std::string_view(bytes).substr(start + table);
  std::uint64_t cells_size = 0;
  if (rest.size() < 8 || (std::memcpy(&cells_size, rest.data(), 8), cells_size > rest.size() - 8))
    throw fault("payload", "shorter than its cells (the file is damaged)");
  ConfigurationSpace cs = [&] {
    try {
      ConfigurationSpace c = ConfigurationSpace::from_cells_bytes(world.obstacles(), world.cspace_options(),
                                                                  rest.substr(8, cells_size));
      adopt_prepared_tangents(c, rest.substr(8 + cells_size));
      return c;
    } catch (const std::invalid_argument& e) {
      throw fault("payload", e.what());
    }
  }();
  if (!world.adopt_cspace(std::move(cs))) throw fault("world", "this world's C-space was built already");
}

void load_prepared_world(World& world, const std::string& path, const std::string& cspace_name) {
  load_prepared_world_bytes(world, read_text_file(path), path, cspace_name);
}

}  // namespace psoplan

#pragma once
// A prepared world: a world's C-space cells, and which of its tangents are free (each tested
// exactly once), written to disk once (`psoplan prepare`), so that plan, batch and programs load
// them in milliseconds instead of building and testing them again.
//
// The file: a magic line, the format version, the world's fingerprint (World::fingerprint: the
// obstacles bit for bit, radius, bounds, disk sides, model) and those options in the clear (to
// say which one differs), the payload's size, the checksum of the whole file (FNV-1a 64, the
// header included, its own 8 bytes as 0: header damage reads as damage), then the payload: one
// fingerprint per obstacle (to name the first that differs), the size of the cells (8 bytes),
// ConfigurationSpace::cells_bytes, then ConfigurationSpace::tangents_bytes (empty for --cspace
// kgon). A file is used only for the very world it was made from;
// paths are still judged exactly against the obstacles themselves.
#include <cstdint>
#include <string>

#include "psoplan/geometry/world.h"

namespace psoplan {

// 2: the obstacles' fingerprints; 3: the free tangents; 4: the checksum covers the whole file,
// header too (it covered the payload alone); 5: circles beside narrow doors grown by their own
// inflation, with contacts (issue 33). (A change to what the tangent graph is
// made of, its circles or its inflation, must raise it too: the ids would name other tangents.)
inline constexpr std::uint32_t kPreparedWorldVersion = 5;

// The world's C-space (built now if it was not) as a prepared world's bytes.
std::string prepared_world_bytes(const World& world);
// Writes them to `path` atomically; throws OutputError.
void write_prepared_world(const World& world, const std::string& path);

// Gives `world` the C-space of the prepared world in `path`, before its first use. Throws
// InputError ("<path>: <element>: <fault>") when the file is not a prepared world, has another
// version, is damaged (size or checksum) or was made from another world (other obstacles,
// radius, bounds, disk sides or model), and when `world` has built its C-space already.
// `cspace_name` is the caller's name for the C-space model setting (WorldOptions::cspace) in
// "made for cspace disk, this world's is kgon": the CLI passes its flag, "--cspace".
void load_prepared_world(World& world, const std::string& path, const std::string& cspace_name = "cspace");
// The same from bytes; `name` names them in messages.
void load_prepared_world_bytes(World& world, const std::string& bytes, const std::string& name,
                               const std::string& cspace_name = "cspace");
// The fingerprint of the world a prepared world was made from, once the whole file is checked
// (read a block at a time: its size and checksum); throws InputError as load_prepared_world
// does for a file that is not one, of another version, truncated or damaged.
std::uint64_t prepared_world_fingerprint(const std::string& path);

}  // namespace psoplan

// Checkpoints (output.checkpoint_every) and --resume.  A checkpoint holds
// everything the next step depends on: displacements, velocities, forces,
// bond state, boundary work, the energy and crack histories, the frames
// listed so far and the integrator's own state, so that a resumed run ends
// bitwise identical to an uninterrupted one.  Each is written atomically;
// only the two newest are kept.  A CRC-32 of everything before it guards
// the file: a corrupted checkpoint is refused (exit 2), never resumed from
// (issue 18, item 4).
#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>

#include "checkpoint_files.hpp"
#include "pdsim/core/errors.hpp"
#include "pdsim/output/atomic_file.hpp"
#include "pdsim/run/boundary_conditions.hpp"
#include "pdsim/run/crack_tracker.hpp"
#include "pdsim/run/simulation.hpp"
#include "pdsim/scene/scene.hpp"
#include "pdsim/util/crc32.hpp"

namespace pdsim {

namespace {

// Version 2: magic, payload, CRC-32 of magic and payload, trailer.
// Version 1 had no checksum.
constexpr char kMagic[8] = {'P', 'D', 'S', 'I', 'M', 'C', 'K', '2'};
constexpr char kMagicV1[8] = {'P', 'D', 'S', 'I', 'M', 'C', 'K', '1'};
constexpr char kTrailer[8] = {'E', 'N', 'D', 'O', 'F', 'C', 'K', '2'};
constexpr std::size_t kFrameBytes = sizeof(kMagic) + sizeof(std::uint32_t) + sizeof(kTrailer);

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof(T));
}
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  const std::size_t n = v.size();
  put(o, n);
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
bool get_vec(std::istream& i, std::vector<T>& v, std::size_t expected) {
  std::size_t n = 0;
  get(i, n);
  if (!i || n != expected) return false;
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  return static_cast<bool>(i);
}
void put_str(std::ostream& o, const std::string& s) {
  const std::size_t n = s.size();
  put(o, n);
  o.write(s.data(), static_cast<std::streamsize>(n));
}
bool get_str(std::istream& i, std::string& s) {
  std::size_t n = 0;
  get(i, n);
  if (!i || n > (1u << 30)) return false;
  s.resize(n);
  i.read(s.data(), static_cast<std::streamsize>(n));
  return static_cast<bool>(i);
}

std::uint64_t fingerprint(const Scene& scene) {
  // The resolved scene without the output directory, which --out may change.
  toml::table t = scene.resolved();
  if (auto* out = t.get("output"); out && out->as_table()) out->as_table()->erase("directory");
  std::ostringstream os;
  os << toml::toml_formatter(t);
  return std::hash<std::string>{}(os.str());
}

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%08x", v);
  return buf;
}

// The payload of a checkpoint file (between the magic and the checksum),
// or nullopt when the file is incomplete (shorter than its frame, or its
// trailer missing: a write cut short).  A complete file whose checksum does
// not match, or one of version 1, is refused.
std::optional<std::string> checkpoint_payload(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string bytes = buf.str();
  if (!in || bytes.size() < kFrameBytes) return std::nullopt;
  if (std::equal(kMagicV1, kMagicV1 + 8, bytes.data())) {
    throw InputError(path.string() +
                     ": a checkpoint of an earlier pdsim version, without a checksum; start the run "
                     "again with --overwrite");
  }
  const std::size_t end = bytes.size() - sizeof(kTrailer);
  if (!std::equal(kMagic, kMagic + 8, bytes.data()) || !std::equal(kTrailer, kTrailer + 8, bytes.data() + end)) {
    return std::nullopt;
  }
  const std::size_t body = end - sizeof(std::uint32_t);
  std::uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, sizeof(stored));
  const std::uint32_t computed = crc32(std::string_view(bytes.data(), body));
  if (stored != computed) {
    throw InputError(path.string() + ": the checkpoint is corrupted (CRC-32 " + hex32(computed) + ", stored " +
                     hex32(stored) +
                     "); remove it to resume from an older checkpoint, or start again with "
                     "--overwrite");
  }
  return bytes.substr(sizeof(kMagic), body - sizeof(kMagic));
}

}  // namespace

void Simulation::write_checkpoint(long step, double t) {
  if (links_) {
    write_checkpoint_piece(step, checkpoint_bytes(step, t));
    return;
  }
  const auto dir = checkpoint_dir(output_->dir());
  ensure_directory(dir);
  write_file_atomic(dir / checkpoint_name(step, ".chk"), checkpoint_bytes(step, t));
  keep_newest(dir, ".chk", 2);
}

std::string Simulation::checkpoint_bytes(long step, double t) const {
  const Model& m = *model_;
  std::ostringstream os(std::ios::binary);
  os.write(kMagic, sizeof(kMagic));
  put(os, fingerprint(scene_));
  put(os, step);
  put(os, t);
  put(os, earlier_wall_seconds_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start_).count());
  put_vec(os, m.fields.ux);
  put_vec(os, m.fields.uy);
  put_vec(os, m.fields.vx);
  put_vec(os, m.fields.vy);
  put_vec(os, m.fields.fx);
  put_vec(os, m.fields.fy);
  put_vec(os, m.bonds.alive);
  put_vec(os, m.bonds.list.alive);
  for (const auto& b : m.boundaries) {
    put(os, b.work);
    put(os, b.last_power);
  }
  put(os, boundaries_->last_time());
  put(os, boundaries_->started());
  put(os, m.force_evaluations());
  const std::size_t rows = energy_rows_.size();
  put(os, rows);
  for (const auto& r : energy_rows_) {
    put(os, r.time);
    put(os, r.kinetic);
    put(os, r.strain);
    put(os, r.external_work);
    put_vec(os, r.boundary_work);
  }
  const bool has_crack = static_cast<bool>(crack_);
  put(os, has_crack);
  if (crack_) crack_->save(os);
  const auto& entries = output_->series().entries();
  put(os, entries.size());
  for (const auto& [time, file] : entries) {
    put(os, time);
    put_str(os, file);
  }
  std::ostringstream integ(std::ios::binary);
  integrator_->save_state(integ);
  put_str(os, integ.str());
  put(os, crc32(os.str()));
  os.write(kTrailer, sizeof(kTrailer));
  return os.str();
}

bool Simulation::load_checkpoint() {
  if (links_) return load_checkpoint_pieces();
  const auto dir = checkpoint_dir(output_->dir());
  refuse_checkpoints_of_ranks(dir);
  auto all = checkpoint_files(dir, ".chk");
  std::reverse(all.begin(), all.end());  // newest first
  for (const auto& path : all) {
    if (adopt_checkpoint(path)) {
      std::cerr << "pdsim: resuming from " << path.string() << " (step " << start_step_ << ")\n";
      return true;
    }
  }
  return false;
}

// This process's state (one rank's, on several) from a checkpoint file,
// when it is complete and consistent with this run (false: try an older
// one); a corrupted file, or one of another scene, is an input error.
bool Simulation::adopt_checkpoint(const std::filesystem::path& path) {
  Model& m = *model_;
  const auto payload = checkpoint_payload(path);
  if (!payload) {
    std::cerr << "pdsim: " << path.string() << " is incomplete; trying an older checkpoint\n";
    return false;
  }
  std::istringstream in(*payload, std::ios::binary);
  std::uint64_t fp = 0;
  get(in, fp);
  if (fp != fingerprint(scene_)) {
    throw InputError(path.string() +
                     ": this checkpoint belongs to a different scene (or other overrides); "
                     "resume with the same scene and --set options, or remove it");
  }
  long step = 0;
  double t = 0;
  double wall = 0;
  get(in, step);
  get(in, t);
  get(in, wall);
  Fields f = m.fields;
  std::vector<std::uint64_t> alive;
  std::vector<std::uint8_t> list_alive;
  const std::size_t cells = m.grid.cells();
  if (!get_vec(in, f.ux, cells) || !get_vec(in, f.uy, cells) || !get_vec(in, f.vx, m.fields.vx.size()) ||
      !get_vec(in, f.vy, m.fields.vy.size()) || !get_vec(in, f.fx, cells) || !get_vec(in, f.fy, cells) ||
      !get_vec(in, alive, m.bonds.alive.size()) || !get_vec(in, list_alive, m.bonds.list.alive.size())) {
    return false;
  }
  std::vector<std::pair<double, double>> works(m.boundaries.size());
  for (auto& w : works) {
    get(in, w.first);
    get(in, w.second);
  }
  double prev_time = 0;
  bool started = false;
  std::size_t evaluations = 0;
  get(in, prev_time);
  get(in, started);
  get(in, evaluations);
  std::size_t rows = 0;
  get(in, rows);
  if (!in || rows > (1u << 28)) return false;
  std::vector<EnergyRow> energy(rows);
  bool ok = true;
  for (auto& r : energy) {
    get(in, r.time);
    get(in, r.kinetic);
    get(in, r.strain);
    get(in, r.external_work);
    ok = ok && get_vec(in, r.boundary_work, m.boundaries.size());
  }
  bool has_crack = false;
  get(in, has_crack);
  if (!ok || has_crack != static_cast<bool>(crack_)) return false;
  if (crack_) crack_->load(in);
  std::size_t entries = 0;
  get(in, entries);
  if (!in || entries > (1u << 24)) return false;
  std::vector<std::pair<double, std::string>> frames(entries);
  for (auto& fr : frames) {
    get(in, fr.first);
    ok = ok && get_str(in, fr.second);
  }
  std::string integ;
  ok = ok && get_str(in, integ);
  // The payload ends exactly here.
  if (!ok || !in || in.peek() != std::char_traits<char>::eof()) return false;

  // Complete and consistent: adopt it.
  m.fields = std::move(f);
  m.bonds.alive = std::move(alive);
  m.bonds.list.alive = std::move(list_alive);
  for (std::size_t i = 0; i < works.size(); ++i) {
    m.boundaries[i].work = works[i].first;
    m.boundaries[i].last_power = works[i].second;
  }
  boundaries_->restore(prev_time, started);
  energy_rows_ = std::move(energy);
  output_->series().restore(std::move(frames));
  std::istringstream is(integ, std::ios::binary);
  integrator_->load_state(is);
  start_step_ = step;
  start_time_ = t;
  earlier_wall_seconds_ = wall;
  summary_.time = t;
  return true;
}

}  // namespace pdsim

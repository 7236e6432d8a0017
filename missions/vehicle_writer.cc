// The corrected vehicle folder: calibrated quantities rewritten line by line.
#include "missions/vehicle_writer.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/quantity_table.h"
#include "missions/control_reader.h"
#include "missions/input_error.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (c == '\n') ? ' ' : c;
  }
  return out + "\"";
}

std::string Num(double x) { return fmt::format("{}", x); }

// The value text of a file's key, in file units: from the gains for control.yaml, else from
// the vehicle (a list key, a 3-vector or a gain row, from its component rows).
// The values of a key as its file holds them (file units; several for a list).
std::vector<double> FileValues(
    const Vehicle& v, const ControllerGains* gains, const std::string& file, const std::string& key) {
  if (file == "control.yaml") {
    if (gains == nullptr)
      throw std::invalid_argument("control.yaml: " + key + " needs the controller gains");
  }
  std::vector<double> values;
  if (file == "control.yaml") {
    for (const QuantityRow& r : ControlQuantityRows())
      if (r.key == key) values.push_back(ControlValue(*gains, r) * r.file_factor);
  } else {
    for (const QuantityRow& r : QuantityRows(v))
      if (r.key == key) values.push_back(FileValue(v, r));
  }
  if (values.empty()) throw std::invalid_argument("not a calibratable vehicle quantity: " + key);
  return values;
}

std::string ValueText(
    const Vehicle& v, const ControllerGains* gains, const std::string& file, const std::string& key) {
  std::vector<std::string> parts;
  for (double x : FileValues(v, gains, file, key)) parts.push_back(Num(x));
  if (parts.size() == 1) return parts[0];
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

// The provenance of the vehicle files and, if it has one, control.yaml.
FolderProvenance ReadProvenance(
    const fs::path& folder, Vehicle* vehicle = nullptr, ControllerGains* gains = nullptr) {
  FolderProvenance prov;
  const Vehicle v = ReadVehicle(folder, &prov);
  if (fs::is_regular_file(folder / "control.yaml")) {
    ProvenanceMap pm;
    const ControllerGains g = ReadControllerGains(folder, v, &pm);
    prov["control.yaml"] = pm;
    if (gains) *gains = g;
  }
  if (vehicle) *vehicle = v;
  return prov;
}

std::vector<std::string> ReadLines(const fs::path& f) {
  std::ifstream in(f);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

void WriteLines(const fs::path& f, const std::vector<std::string>& lines) {
  std::ofstream out(f, std::ios::trunc);
  for (const auto& l : lines) out << l << "\n";
  if (!out) throw std::runtime_error(f.string() + ": cannot write");
}

std::string Leaf(const std::string& key) {
  const auto d = key.rfind('.');
  return d == std::string::npos ? key : key.substr(d + 1);
}

std::string Indent(const std::string& line) { return line.substr(0, line.find_first_not_of(' ')); }

// The note of a calibrated quantity.  A control.yaml gain row holds 8 entries and one
// source: when some are refit, the note keeps what the others came from.
std::string Note(const CalibratedQuantity& q, const Provenance* before) {
  // A derived row (simauv design) says in its own note what it replaced.
  if (q.file != "control.yaml" || before == nullptr || SourceName(before->source) == q.source ||
      q.source == "derived")
    return q.note;
  const std::optional<QuantityRow> gain = [&]() -> std::optional<QuantityRow> {
    for (const QuantityRow& r : ControlQuantityRows())
      if (r.key == q.key && r.vector_component) return r;
    return std::nullopt;
  }();
  if (!gain) return q.note;
  std::string s = q.note + "; the other entries as before (" + std::string(SourceName(before->source));
  if (!before->note.empty()) s += ": " + before->note;
  return s + ")";
}

}  // namespace

CalibratedQuantity VehicleQuantityKey(
    const std::string& name, const Vehicle& vehicle, const std::string& note) {
  std::optional<QuantityRow> row = FindQuantity(name, vehicle);
  if (!row) row = FindControlQuantity(name);
  if (!row)
    throw std::invalid_argument(
        "'" + name + "' is not a quantity of a vehicle file (core/quantity_table.h)");
  return {row->file, row->key, note};
}

void WriteVehicleFolder(const fs::path& source, const Vehicle& vehicle,
    const std::vector<CalibratedQuantity>& calibrated, const fs::path& out,
    const ControllerGains* gains) {
  FolderProvenance prov = ReadProvenance(source);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error(out.string() + ": cannot create the folder: " + ec.message());
  for (const auto& e : fs::directory_iterator(source))
    if (e.is_regular_file())
      fs::copy_file(e.path(), out / e.path().filename(), fs::copy_options::overwrite_existing);
  for (const CalibratedQuantity& q : calibrated) {
    const fs::path f = out / q.file;
    std::vector<std::string> lines = ReadLines(f);
    const auto& pm = prov[q.file];
    const auto it = pm.find(q.key);
    const std::string text = fmt::format("{}: {{value: {}, source: {}, note: {}}}", Leaf(q.key),
        ValueText(vehicle, gains, q.file, q.key), q.source,
        Quote(Note(q, it == pm.end() ? nullptr : &it->second)));
    if (it != pm.end() && it->second.line > 0 && it->second.line <= static_cast<int>(lines.size())) {
      std::string& l = lines[it->second.line - 1];
      l = Indent(l) + text;
      WriteLines(f, lines);
      continue;
    }
    // Absent in the source: insert beside a sibling.
    if (q.key.rfind("derivatives.", 0) == 0) {
      for (std::size_t k = 0; k < lines.size(); ++k)
        if (lines[k].rfind("derivatives:", 0) == 0) {
          lines.insert(lines.begin() + k + 1, "  " + text);
          break;
        }
    } else if (q.key.rfind("planes[", 0) == 0) {
      const std::string sibling = q.key.substr(0, q.key.find(']') + 1) + ".lift_slope_per_rad";
      const auto s = pm.find(sibling);
      if (s == pm.end()) throw std::runtime_error("cannot place " + q.key + " in " + f.string());
      lines.insert(lines.begin() + s->second.line, Indent(lines[s->second.line - 1]) + text);
    } else if (const auto dot = q.key.find('.'); dot != std::string::npos) {
      // A key of a nested mapping (control.yaml's `integral.sternplane`): under its parent,
      // which is added at the end if the file lacks it.
      const std::string parent = q.key.substr(0, dot) + ":";
      std::size_t k = 0;
      while (k < lines.size() && lines[k] != parent) ++k;
      if (k == lines.size()) lines.push_back(parent);
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(k) + 1, "  " + text);
    } else {
      lines.push_back(text);
    }
    WriteLines(f, lines);
    prov = ReadProvenance(out);  // line numbers moved
  }
  // The written folder must read back to the calibrated values.
  Vehicle back;
  ControllerGains back_gains;
  try {
    ReadProvenance(out, &back, &back_gains);
  } catch (const InputError& e) {
    throw std::runtime_error(
        std::string("the corrected vehicle folder does not read back: ") + e.what());
  }
  // The file's value is printed exactly; a quantity in other file units (degrees) comes back
  // through the conversion to SI and out again, which may move its last bit or two.
  for (const CalibratedQuantity& q : calibrated) {
    const std::vector<double> a = FileValues(vehicle, gains, q.file, q.key),
                              b = FileValues(back, &back_gains, q.file, q.key);
    bool same = a.size() == b.size();
    for (std::size_t k = 0; same && k < a.size(); ++k)
      same = std::abs(a[k] - b[k]) <= 1e-12 * std::max(std::abs(a[k]), 1e-300);
    const std::string want = ValueText(vehicle, gains, q.file, q.key),
                      got = ValueText(back, &back_gains, q.file, q.key);
    if (!same)
      throw std::runtime_error(
          fmt::format("{}: {} reads back as {}, not {}", out.string(), q.key, got, want));
  }
}

}  // namespace simauv

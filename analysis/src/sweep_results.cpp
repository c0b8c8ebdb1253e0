#include "sweep_results.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "hdf5_util.hpp"
#include "json_read.hpp"

namespace hf::analysis {
namespace {

namespace fs = std::filesystem;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::map<std::string, std::string> group_attributes(hid_t file, const std::string& group) {
  if (!link_exists(file, group)) return {};
  H5Id g = open_group(file, group);
  return read_attributes_as_text(g);
}

// A JSON value as the text an HDF5 attribute of analysis.h5 reads as: null is NaN there.
std::string attribute_text(const JsonValue& v) { return v.kind == JsonValue::Kind::Null ? "nan" : v.text; }

std::map<std::string, std::string> object_texts(const JsonValue& object) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : object.members) out[k] = attribute_text(v);
  return out;
}

// A point's row from its summary.json alone, when its analysis.h5 is gone (a point of an earlier
// session whose summary was committed and restored): summary.json's numbers carry 12 significant
// digits, and the row's provenance says where it came from.
TableRow row_from_summary_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw FileError(path.string() + ": cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  JsonValue doc;
  try {
    doc = parse_json(text);
  } catch (const std::invalid_argument& e) {
    throw FileError(path.string() + ": " + e.what());
  }
  if (doc.kind != JsonValue::Kind::Object) throw FileError(path.string() + ": not a JSON object");
  TableRow r;
  for (const auto& [k, v] : doc.members) {
    if (v.kind == JsonValue::Kind::Object) {
      if (k == "config") r.config = object_texts(v);
      if (k == "settings") r.settings = object_texts(v);
      if (k == "provenance") r.provenance = object_texts(v);
    } else if (v.kind != JsonValue::Kind::Array) {
      r.summary[k] = attribute_text(v);
    }
  }
  if (r.summary.empty() || r.config.empty()) throw FileError(path.string() + ": not an analysis summary (no numbers or no config)");
  r.provenance["row_source"] = "summary.json";
  return r;
}

}  // namespace

bool is_number(const std::string& s, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

std::string TableRow::regime() const {
  auto it = summary.find("period_velocity_status");
  return it != summary.end() && it->second == "periodic" ? "periodic" : "aperiodic";
}

double run_wall_seconds(const std::string& run_log) {
  std::ifstream in(run_log);
  const std::regex discharge(R"(discharge: \d+ steps in ([0-9.eE+-]+) s)"), fill(R"(fill: settled .*steps, ([0-9.eE+-]+) s\))");
  double total = 0;
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, discharge) || std::regex_search(line, m, fill)) total += std::stod(m[1]);
  return total;
}

std::vector<TableRow> read_series_rows(const std::string& series, const std::string& key,
                                       const std::vector<SeriesPoint>& points, std::vector<std::string>* missing) {
  std::vector<TableRow> rows;
  for (const auto& p : points) {
    const fs::path analysis = fs::path(p.dir) / "analysis.h5", summary = fs::path(p.dir) / "summary.json";
    const fs::path run_log = fs::path(p.dir) / "run.log";
    TableRow r;
    if (fs::exists(analysis)) {
      const H5Id file = open_file_read(analysis.string());
      r.summary = group_attributes(file, "/summary");
      r.config = group_attributes(file, "/config");
      r.settings = group_attributes(file, "/settings");
      r.provenance = group_attributes(file, "/provenance");
    } else if (fs::exists(summary)) {
      r = row_from_summary_json(summary);
    } else {
      if (missing) missing->push_back(p.value);
      continue;
    }
    r.series = series;
    r.key = key;
    r.value = p.value;
    r.wall_seconds = fs::exists(run_log) ? run_wall_seconds(run_log.string()) : NAN;
    rows.push_back(std::move(r));
  }
  return rows;
}

H5Id write_table_files(const std::vector<TableRow>& rows, const std::string& out_dir, const std::string& stem) {
  // Columns: every summary key any row has; numeric where every present value is a number.
  std::set<std::string> names;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.summary) names.insert(k);
  std::map<std::string, bool> numeric;
  for (const auto& n : names) {
    bool all = true;
    for (const auto& r : rows) {
      double v;
      auto it = r.summary.find(n);
      if (it != r.summary.end() && !is_number(it->second, v)) all = false;
    }
    numeric[n] = all;
  }

  fs::create_directories(out_dir);
  {
    std::ofstream csv(fs::path(out_dir) / (stem + ".csv"));
    csv << "series,key,value,regime,wall_seconds";
    for (const auto& n : names) csv << ',' << csv_field(n);
    csv << '\n';
    for (const auto& r : rows) {
      csv << csv_field(r.series) << ',' << csv_field(r.key) << ',' << csv_field(r.value) << ',' << r.regime() << ','
          << r.wall_seconds;
      for (const auto& n : names) {
        auto it = r.summary.find(n);
        csv << ',' << (it == r.summary.end() ? "" : csv_field(it->second));
      }
      csv << '\n';
    }
    if (!csv) throw FileError(out_dir + "/" + stem + ".csv: cannot be written");
  }
  H5Id file = create_file((fs::path(out_dir) / (stem + ".h5")).string());
  write_string_attribute(file, "regime_rule", "periodic when the analysis' period_velocity_status is periodic");
  {
    H5Id cols = create_group(file, "/columns");
    std::vector<double> value(rows.size()), periodic(rows.size()), wall(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!is_number(rows[i].value, value[i])) value[i] = NAN;
      periodic[i] = rows[i].regime() == "periodic";
      wall[i] = rows[i].wall_seconds;
    }
    write_doubles(cols, "value", value, {rows.size()});
    write_doubles(cols, "periodic", periodic, {rows.size()});
    write_doubles(cols, "wall_seconds", wall, {rows.size()});
    for (const auto& n : names) {
      if (!numeric[n]) continue;
      std::vector<double> c(rows.size(), NAN);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        auto it = rows[i].summary.find(n);
        if (it != rows[i].summary.end()) is_number(it->second, c[i]);
      }
      write_doubles(cols, n, c, {rows.size()});
    }
  }
  H5Id pts = create_group(file, "/points");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    H5Id g = create_group(pts, std::to_string(i));
    write_string_attribute(g, "series", rows[i].series);
    write_string_attribute(g, "key", rows[i].key);
    write_string_attribute(g, "value", rows[i].value);
    write_string_attribute(g, "regime", rows[i].regime());
    for (const auto& [k, v] : rows[i].summary)
      if (!numeric[k]) write_string_attribute(g, "summary." + k, v);
    for (const auto& [prefix, m] : {std::pair{"config.", &rows[i].config}, {"settings.", &rows[i].settings},
                                     {"provenance.", &rows[i].provenance}})
      for (const auto& [k, v] : *m) write_string_attribute(g, prefix + k, v);
  }
  return file;
}

std::size_t write_series_table(const std::string& series, const std::string& key, const std::vector<SeriesPoint>& points,
                               const std::string& out_dir, std::vector<std::string>* missing) {
  const std::vector<TableRow> rows = read_series_rows(series, key, points, missing);
  const H5Id file = write_table_files(rows, out_dir, "table");
  write_string_attribute(file, "series", series);
  write_string_attribute(file, "key", key);
  return rows.size();
}

}  // namespace hf::analysis

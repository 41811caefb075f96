#include "sim/run/outputs.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace rowsim::run {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File openForWriting(const std::filesystem::path& file) {
  File f(std::fopen(file.c_str(), "w"));
  if (!f) throw std::runtime_error(file.string() + ": cannot write");
  return f;
}

void finish(File& f, const std::filesystem::path& file) {
  if (std::ferror(f.get()) || std::fclose(f.release()) != 0) {
    throw std::runtime_error(file.string() + ": write failed");
  }
}

// A CSV file's rows, built in memory and written in large blocks.
// Numbers are written as printf's %.9g writes them (std::to_chars with
// precision 9 is specified to give the same characters, NaN and -0
// included, at about half the cost): enough for a micrometre on a 100 m
// field, and the same bytes for the same doubles, so runs compare byte for
// byte.
class CsvWriter {
 public:
  explicit CsvWriter(const std::filesystem::path& file) : file_(file), f_(openForWriting(file)) {}

  void header(const char* names) {
    text_ += names;
    text_ += '\n';
  }
  void number(double value) {
    separate();
    char digits[32];
    const std::to_chars_result r =
        std::to_chars(digits, digits + sizeof digits, value, std::chars_format::general, 9);
    text_.append(digits, r.ptr);
  }
  void integer(long long value) {
    separate();
    char digits[24];
    const std::to_chars_result r = std::to_chars(digits, digits + sizeof digits, value);
    text_.append(digits, r.ptr);
  }
  void endRow() {
    text_ += '\n';
    first_ = true;
    if (text_.size() >= kBlockBytes) flush();
  }
  void close() {
    flush();
    finish(f_, file_);
  }

 private:
  static constexpr std::size_t kBlockBytes = 1 << 16;
  void separate() {
    if (!first_) text_ += ',';
    first_ = false;
  }
  void flush() {
    std::fwrite(text_.data(), 1, text_.size(), f_.get());
    text_.clear();
  }

  std::filesystem::path file_;
  File f_;
  std::string text_;
  bool first_ = true;
};

}  // namespace

void writeTraceCsv(const Simulation& sim, const std::filesystem::path& file) {
  CsvWriter csv(file);
  std::string names;
  for (std::size_t c = 0; c < kTraceColumns.size(); ++c) {
    names += (c == 0 ? "" : ",");
    names += kTraceColumns[c].name;
  }
  csv.header(names.c_str());
  for (const TraceRow& r : sim.trace()) {
    for (const TraceColumn& column : kTraceColumns) csv.number(r.*column.value);
    csv.endRow();
  }
  csv.close();
}

void writePsdCsv(const LateralSpectra& spectra, const std::filesystem::path& file) {
  CsvWriter csv(file);
  csv.header("frequency_cpm,tractor_psd_mm2_m,implement_psd_mm2_m");
  for (std::size_t k = 0; k < spectra.tractor.frequency_cpm.size(); ++k) {
    csv.number(spectra.tractor.frequency_cpm[k]);
    csv.number(1e6 * spectra.tractor.density_m2_cpm[k]);
    csv.number(1e6 * spectra.implement.density_m2_cpm[k]);
    csv.endRow();
  }
  csv.close();
}

void writeStationsCsv(const std::vector<StationRow>& stations, const std::filesystem::path& file) {
  CsvWriter csv(file);
  csv.header("distance_m,tractor_offset_m,implement_offset_m");
  for (const StationRow& r : stations) {
    csv.number(r.distance_m);
    csv.number(r.tractor_offset_m);
    csv.number(r.implement_offset_m);
    csv.endRow();
  }
  csv.close();
}

void writeFacesCsv(const Simulation& sim, const std::filesystem::path& file) {
  CsvWriter csv(file);
  csv.header("face,t_s,samples,valid,found,detected_y_m,truth_y_m,voltage_v,in_run");
  for (const FaceRow& r : sim.faces()) {
    csv.integer(r.face);
    csv.number(r.t_s);
    csv.integer(r.samples);
    csv.integer(r.valid);
    csv.integer(r.found ? 1 : 0);
    csv.number(r.detected_y_m);
    csv.number(r.truth_y_m);
    csv.number(r.voltage_v);
    csv.integer(r.in_run ? 1 : 0);
    csv.endRow();
  }
  csv.close();
}

void writeJson(const nlohmann::json& json, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << json.dump(2) << "\n";
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace rowsim::run

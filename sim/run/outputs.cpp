#include "sim/run/outputs.hpp"

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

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

}  // namespace

// Numbers are printed with %.9g: enough for a micrometre on a 100 m field,
// and the same bytes for the same doubles, so runs compare byte for byte.
void writeTraceCsv(const Simulation& sim, const std::filesystem::path& file) {
  File f = openForWriting(file);
  for (std::size_t c = 0; c < kTraceColumns.size(); ++c) {
    std::fprintf(f.get(), c == 0 ? "%s" : ",%s", kTraceColumns[c].name);
  }
  std::fputc('\n', f.get());
  for (const TraceRow& r : sim.trace()) {
    for (std::size_t c = 0; c < kTraceColumns.size(); ++c) {
      std::fprintf(f.get(), c == 0 ? "%.9g" : ",%.9g", r.*kTraceColumns[c].value);
    }
    std::fputc('\n', f.get());
  }
  finish(f, file);
}

void writePsdCsv(const LateralSpectra& spectra, const std::filesystem::path& file) {
  File f = openForWriting(file);
  std::fputs("frequency_cpm,tractor_psd_mm2_m,implement_psd_mm2_m\n", f.get());
  for (std::size_t k = 0; k < spectra.tractor.frequency_cpm.size(); ++k) {
    std::fprintf(f.get(), "%.9g,%.9g,%.9g\n", spectra.tractor.frequency_cpm[k],
                 1e6 * spectra.tractor.density_m2_cpm[k],
                 1e6 * spectra.implement.density_m2_cpm[k]);
  }
  finish(f, file);
}

void writeStationsCsv(const std::vector<StationRow>& stations, const std::filesystem::path& file) {
  File f = openForWriting(file);
  std::fputs("distance_m,tractor_offset_m,implement_offset_m\n", f.get());
  for (const StationRow& r : stations) {
    std::fprintf(f.get(), "%.9g,%.9g,%.9g\n", r.distance_m, r.tractor_offset_m,
                 r.implement_offset_m);
  }
  finish(f, file);
}

void writeFacesCsv(const Simulation& sim, const std::filesystem::path& file) {
  File f = openForWriting(file);
  std::fputs("face,t_s,samples,valid,found,detected_y_m,truth_y_m,voltage_v,in_run\n", f.get());
  for (const FaceRow& r : sim.faces()) {
    std::fprintf(f.get(), "%lld,%.9g,%d,%d,%d,%.9g,%.9g,%.9g,%d\n", static_cast<long long>(r.face),
                 r.t_s, r.samples, r.valid, r.found ? 1 : 0, r.detected_y_m, r.truth_y_m,
                 r.voltage_v, r.in_run ? 1 : 0);
  }
  finish(f, file);
}

void writeJson(const nlohmann::json& json, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << json.dump(2) << "\n";
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace rowsim::run

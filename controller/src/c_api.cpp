// The plugin ABI (rowguide.h) over the C++ controller. Every entry point
// catches everything: no exception may cross into a C host.
#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "config_help.h"
#include "config_parser.h"
#include "controller.h"
#include "rowguide/rowguide.h"

struct rg_controller {
  explicit rg_controller(const rowguide::Config& config) : controller(config) {}

  rowguide::Controller controller;
  std::vector<rowguide::Sample> samples;  // the face converted, reused across steps
};

namespace {

void write_error(const std::string& message, char* error, size_t error_len) {
  if (error == nullptr || error_len == 0) return;
  const size_t length = std::min(message.size(), error_len - 1);
  std::memcpy(error, message.data(), length);
  error[length] = '\0';
}

void write_safe_command(rg_command* out) {
  if (out == nullptr) return;
  out->voltage_v = 0.0;
  out->target_y_m = 0.0;
  out->target_found = 0;
}

}  // namespace

extern "C" {

uint32_t rg_abi_version(void) { return RG_ABI_VERSION; }

rg_controller* rg_create(const char* config, char* error, size_t error_len) {
  try {
    const rowguide::ParsedConfig parsed = rowguide::parse_config(config ? config : "");
    if (!parsed.config) {
      write_error(parsed.error, error, error_len);
      return nullptr;
    }
    rg_controller* controller = new rg_controller(*parsed.config);
    write_error("", error, error_len);
    return controller;
  } catch (const std::exception& failure) {
    write_error(std::string("rowguide: ") + failure.what(), error, error_len);
  } catch (...) {
    write_error("rowguide: unknown failure", error, error_len);
  }
  return nullptr;
}

int rg_step(rg_controller* c, const rg_scan* scan, rg_command* out) {
  if (c == nullptr || scan == nullptr || out == nullptr ||
      (scan->samples == nullptr && scan->count > 0)) {
    write_safe_command(out);
    return RG_ERROR_ARGUMENT;
  }
  try {
    c->samples.resize(scan->count);
    for (uint32_t i = 0; i < scan->count; ++i) {
      const rg_sample& in = scan->samples[i];
      c->samples[i] = {in.t_s, in.angle_rad, in.range_m, in.valid != 0};
    }
    const rowguide::Command command = c->controller.step(c->samples.data(), c->samples.size());
    out->voltage_v = command.voltage_v;
    out->target_y_m = command.target_y_m;
    out->target_found = command.target_found ? 1 : 0;
    return RG_OK;
  } catch (...) {
    write_safe_command(out);
    return RG_ERROR_INTERNAL;
  }
}

void rg_destroy(rg_controller* c) { delete c; }

const char* rg_config_help(void) {
  try {
    static const std::string text = rowguide::config_help_text();
    return text.c_str();
  } catch (...) {
    return "rowguide: configuration help unavailable (out of memory); see rowguide.h";
  }
}

}  // extern "C"

/*
 * rowguide.h - plugin ABI v1 of the row-guidance controller.
 *
 * This is the software of the tractor's computer: once per mirror face it
 * turns the laser scanner's samples into a cross-section profile, detects the
 * crop row (or the line-marker groove) in it, smooths the detected position
 * with a moving average, and commands the hydraulic slide's solenoid valve.
 * It never reads a clock, does no I/O and keeps no global state; every
 * controller is independent. Plain C (C99 and later, and C++): no C++ types
 * cross this boundary and no exception leaves it.
 *
 * Frames and signs. The sensor frame has its origin at the scanner's mirror,
 * lateral axis y positive to the LEFT of the direction of travel, z up.
 * Mirror angle alpha = 0 points straight down, positive alpha points left, so
 * a sample (alpha, L) lies at y = L sin(alpha) and at a height
 * mount_height_m - L cos(alpha) above the nominal soil surface.
 * A positive valve voltage drives the implement LEFT (+y).
 *
 * Configuration string. `key=value` pairs separated by ';', whitespace around
 * keys and values ignored, empty pairs ignored; NULL or "" means all
 * defaults. Unknown keys, repeated keys, malformed values and out-of-range
 * values make rg_create fail with a message that names the key.
 * rg_config_help() returns the same table as text.
 *
 *   key             unit  default                    allowed
 *   mode            -     row                        row | groove
 *       row: the target is the crop canopy standing above the soil;
 *       groove: the target is the V-groove line-marker trace cut below it.
 *   mount_height_m  m     0.4                        0.25 .. 0.75
 *       nominal height of the mirror above the soil. Only a reference: the
 *       soil surface is estimated from every scan, so the true height may
 *       differ by tens of mm and the soil may look tilted.
 *   threshold_mm    mm    row 25, groove 20          1 .. 100
 *       how far beyond the estimated soil surface (above it in row mode,
 *       below it in groove mode) a point must lie to count as target. Row:
 *       plants are about 60 mm tall, and 25 mm is three times the RMS
 *       (about 8 mm) of harrowed soil, so clods are not taken for plants;
 *       groove: it is 70 mm deep, and 20 mm keeps roughness out of it.
 *   min_width_mm    mm    row 20, groove 15          0 .. 500
 *   max_width_mm    mm    row 250, groove 120        >0 .. 750
 *       plausible width of the target where it crosses the threshold. A
 *       soybean canopy is about 60-250 mm wide, but a scan line often
 *       crosses a young plant through a single leaflet (20-30 mm); the 60 mm wide, 70 mm deep
 *       groove is about 43 mm wide 20 mm below the soil. min <= max.
 *   max_gap_mm      mm    row 100, groove 20         0 .. 200
 *       target points closer together laterally than this belong to the same
 *       target, bridging dropouts and non-target samples between them. Row:
 *       a canopy spans about 100 mm, and a scan line past the stem sees its
 *       leaves 20-40 mm apart; groove: a gap of a third of the V's 60 mm top
 *       is soil between two hollows.
 *   min_points      -     3                          1 .. 100
 *       fewest target points a plausible target has.
 *   window_mm       mm    180                        >0 .. 500
 *       a target whose centre lies farther than this from the sensor centre
 *       is not accepted (the real sensor measured within +-180 mm).
 *   moving_average  -     3                          integer 1 .. 9
 *       number N of the latest detected positions that are averaged.
 *   deadband_mm     mm    10                         0 .. 100
 *       no voltage while |moving average| <= deadband_mm.
 *   gain_v_per_mm   V/mm  0.06                       >0 .. 1
 *       proportional gain: voltage = gain_v_per_mm * average_mm.
 *   v_min_v         V     1                          0 .. 12
 *   v_max_v         V     8                          >0 .. 12
 *       voltage magnitude limits outside the dead band: the valve's linear
 *       range (cylinder speed proportional to voltage). v_min_v <= v_max_v.
 *   lost_target     -     stop                       stop | hold
 *       what a face without a plausible target does, see below.
 *
 * Algorithm, once per face (rg_step):
 *   1. Valid samples become profile points (invalid ones are skipped).
 *   2. A soil line is fitted across the profile, robust to the target:
 *      the line through two profile points that most points lie near,
 *      penalising points clearly on the non-target side (soil has little
 *      below it in row mode, above it in groove mode), then refined by
 *      least squares on the points that are not beyond the threshold on
 *      the target side, until that set stops changing. This absorbs rough
 *      soil, sensor height changes and roll of the implement, and a canopy
 *      covering two thirds of the swath does not lift it.
 *   3. Points beyond the threshold form candidate targets; edges are
 *      interpolated where the profile crosses the threshold; the centre is
 *      the mid-point of the edges. Of the plausible candidates (width,
 *      point count, window) the one with the largest area beyond the
 *      threshold wins, so a weed beside the row loses to the row.
 *   4. A found position enters the moving average of the last N positions.
 *   5. Inside the dead band the voltage is 0; outside it is
 *      gain_v_per_mm * average_mm, its magnitude clamped to
 *      [v_min_v, v_max_v], positive when the target is to the left.
 *
 * Lost target (no plausible target in a face: no valid samples, too few
 * soil points, no candidate, or none plausible):
 *   lost_target=stop (default): the voltage is 0 V, the cylinder stops; the
 *       moving-average history is kept unchanged, so when the target comes
 *       back it is averaged with the positions seen before the loss.
 *   lost_target=hold: the last command's voltage is repeated (0 V if there
 *       was none yet); the history is likewise kept.
 *   In both cases the command reports target_found = 0 and target_y_m = 0.
 */
#ifndef ROWGUIDE_ROWGUIDE_H
#define ROWGUIDE_ROWGUIDE_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__) || defined(__clang__)
#define RG_API __attribute__((visibility("default")))
#else
#define RG_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Version of this ABI; a host refuses a plugin whose rg_abi_version()
 * differs from the RG_ABI_VERSION it was compiled with. */
#define RG_ABI_VERSION 1u

/* rg_step return codes. */
#define RG_OK 0             /* command written */
#define RG_ERROR_ARGUMENT 1 /* NULL pointer, or samples NULL with count > 0 */
#define RG_ERROR_INTERNAL 2 /* unexpected failure (e.g. out of memory) */

/* One laser sample, as the encoder and the displacement sensor give it. */
typedef struct {
  double t_s;       /* time the sample was taken (s); informational */
  double angle_rad; /* mirror angle alpha (rad), 0 straight down, + toward left (+y) */
  double range_m;   /* measured distance L along the beam (m); ignored when !valid */
  int32_t valid;    /* non-zero when the sensor returned a distance in its range */
} rg_sample;

/* The samples of one mirror face (one sweep across the ground). */
typedef struct {
  const rg_sample* samples; /* count samples, any angular order; may be NULL if count == 0 */
  uint32_t count;           /* number of samples */
  uint32_t face;            /* mirror's running face number: the face in use at t = 0
                               (0..faces-1), then +1 each, no wrap; informational */
  double t_s;               /* time the face is handed over, end of face (s); informational */
} rg_scan;

/* What the controller commands after one face. */
typedef struct {
  double voltage_v;     /* valve voltage (V); > 0 drives the implement left (+y) */
  double target_y_m;    /* detected, unfiltered target position (m) rel. to the sensor
                           centre, sensor frame, + left; 0 when not found */
  int32_t target_found; /* 1 when a plausible target was detected in this face, else 0 */
} rg_command;

/* A controller: configuration plus its moving-average history. Opaque. */
typedef struct rg_controller rg_controller;

/* Returns RG_ABI_VERSION of the library. */
RG_API uint32_t rg_abi_version(void);

/* Creates a controller from a configuration string (see above; NULL or ""
 * for defaults). On failure returns NULL and, when error is not NULL and
 * error_len > 0, writes a NUL-terminated reason (truncated to error_len - 1
 * characters) into error; on success error becomes "". Free the result
 * with rg_destroy. */
RG_API rg_controller* rg_create(const char* config, char* error, size_t error_len);

/* Processes one face and writes the valve command into *out. Returns RG_OK,
 * or RG_ERROR_ARGUMENT / RG_ERROR_INTERNAL; on an error the history is
 * unchanged and, when out is not NULL, *out is the safe command (0 V, not
 * found). Time fields are not used by the v1 algorithm: it advances one
 * step per call, i.e. per face. */
RG_API int rg_step(rg_controller* c, const rg_scan* scan, rg_command* out);

/* Frees a controller; NULL is allowed. */
RG_API void rg_destroy(rg_controller* c);

/* Returns a static, NUL-terminated text describing every configuration key
 * with its unit, default and allowed range. Never NULL. */
RG_API const char* rg_config_help(void);

#ifdef __cplusplus
}
#endif

#endif /* ROWGUIDE_ROWGUIDE_H */

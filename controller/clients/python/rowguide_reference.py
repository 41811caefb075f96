"""rowguide's algorithm in Python, standard library only: the reference
controller for the co-simulation protocol.

It implements what controller/README.md and rowguide.h describe, step for
step and in the same order of floating-point operations as controller/src,
so that on the same machine it usually gives the same bits: profile, robust
soil line (consensus, then least-squares refinement), candidate targets with
interpolated edges, the largest plausible one, moving average, dead band and
proportional law, lost-target policy. Units: SI inside (m, V), the
configuration keys in the thesis's mm where their names say so.

Sums are plain left-to-right loops on purpose: Python 3.12's sum() of floats
is compensated and would round differently from C++.
"""

import math
import re

_NUMBER = re.compile(r"-?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\Z")
_INTEGER = re.compile(r"-?\d+\Z")

# name: (lowest, lowest excluded, highest, unit); the ranges of config_keys.h
_REAL_KEYS = {
    "mount_height_m": (0.25, False, 0.75, "m"),
    "threshold_mm": (1.0, False, 100.0, "mm"),
    "min_width_mm": (0.0, False, 500.0, "mm"),
    "max_width_mm": (0.0, True, 750.0, "mm"),
    "max_gap_mm": (0.0, False, 200.0, "mm"),
    "window_mm": (0.0, True, 500.0, "mm"),
    "deadband_mm": (0.0, False, 100.0, "mm"),
    "gain_v_per_mm": (0.0, True, 1.0, "V/mm"),
    "v_min_v": (0.0, False, 12.0, "V"),
    "v_max_v": (0.0, True, 12.0, "V"),
}
_INTEGER_KEYS = {"min_points": (1, 100), "moving_average": (1, 9)}

MIN_SOIL_POINTS = 5           # a line with redundancy: fewer and one clod decides it
_MAX_CONSENSUS_POINTS = 48    # lines through pairs of at most this many points
_MIN_PAIR_SPAN_FRACTION = 0.25
_NON_TARGET_SIDE_PENALTY = 2
_MAX_REFITS = 20
_MIN_SPREAD_M = 1e-6
_M_PER_MM = 1e-3
_MM_PER_M = 1e3


class ConfigError(ValueError):
    """A configuration string rowguide would refuse, with the reason."""


class Config:
    """The controller's parameters; the defaults of rowguide's row mode."""

    def __init__(self, mode="row"):
        self.mode = mode
        self.mount_height_m = 0.4
        self.threshold_mm = 20.0 if mode == "groove" else 25.0
        self.min_width_mm = 15.0 if mode == "groove" else 20.0
        self.max_width_mm = 120.0 if mode == "groove" else 250.0
        self.max_gap_mm = 20.0 if mode == "groove" else 100.0
        self.min_points = 3
        self.window_mm = 180.0
        self.moving_average = 3
        self.deadband_mm = 10.0
        self.gain_v_per_mm = 0.06
        self.v_min_v = 1.0
        self.v_max_v = 8.0
        self.lost_target = "stop"


def parse_config(text):
    """A Config from 'key=value;...' as rg_create reads it; ConfigError if refused."""
    pairs = []
    for item in text.split(";"):
        item = item.strip(" \t\r\n")
        if not item:
            continue
        if "=" not in item:
            raise ConfigError("expected key=value, got '%s'" % item)
        key, value = (part.strip(" \t\r\n") for part in item.split("=", 1))
        if not key:
            raise ConfigError("missing key before '=' in '%s'" % item)
        if any(key == earlier for earlier, _ in pairs):
            raise ConfigError("key '%s' is given twice" % key)
        pairs.append((key, value))
    mode = "row"
    for key, value in pairs:
        if key == "mode":
            if value not in ("row", "groove"):
                raise ConfigError("mode: expected 'row' or 'groove', got '%s'" % value)
            mode = value
    config = Config(mode)
    for key, value in pairs:
        if key == "mode":
            continue
        if key == "lost_target":
            if value not in ("stop", "hold"):
                raise ConfigError("lost_target: expected 'stop' or 'hold', got '%s'" % value)
            config.lost_target = value
        elif key in _REAL_KEYS:
            if not _NUMBER.match(value):
                raise ConfigError("%s: expected a number in %s, got '%s'"
                                  % (key, _REAL_KEYS[key][3], value))
            setattr(config, key, float(value))
        elif key in _INTEGER_KEYS:
            if not _INTEGER.match(value):
                raise ConfigError("%s: expected an integer, got '%s'" % (key, value))
            setattr(config, key, int(value))
        else:
            raise ConfigError("unknown key '%s'" % key)
    _validate(config)
    return config


def _validate(config):
    problems = []
    for key, (low, low_excluded, high, unit) in _REAL_KEYS.items():
        value = getattr(config, key)
        if not ((value > low if low_excluded else value >= low) and value <= high):
            problems.append("%s = %r is out of range: allowed %s%r .. %r %s"
                            % (key, value, "> " if low_excluded else "", low, high, unit))
    for key, (low, high) in _INTEGER_KEYS.items():
        if not low <= getattr(config, key) <= high:
            problems.append("%s = %d is out of range: allowed an integer %d .. %d"
                            % (key, getattr(config, key), low, high))
    if config.v_min_v > config.v_max_v:
        problems.append("v_min_v must be <= v_max_v")
    if config.min_width_mm > config.max_width_mm:
        problems.append("min_width_mm must be <= max_width_mm")
    if problems:
        raise ConfigError("; ".join(problems))


def build_profile(samples, mount_height_m):
    """(y, height) points of the valid samples, sorted by y (stable)."""
    points = []
    for _, angle_rad, range_m, valid in samples:
        if valid and math.isfinite(angle_rad) and math.isfinite(range_m) and range_m > 0.0:
            points.append((range_m * math.sin(angle_rad),
                           mount_height_m - range_m * math.cos(angle_rad)))
    points.sort(key=lambda point: point[0])
    return points


def _above(points, line):
    """Height of every point above the line (centre height, slope)."""
    centre, slope = line
    return [height - (centre + slope * y) for y, height in points]


def _excess(points, line, groove):
    """How far every point lies beyond the line toward the target side."""
    above = _above(points, line)
    return [-a for a in above] if groove else above


def _consensus_line(points, groove, threshold_m):
    count = min(len(points), _MAX_CONSENSUS_POINTS)
    last = len(points) - 1
    min_span_m = _MIN_PAIR_SPAN_FRACTION * (points[last][0] - points[0][0])
    half = 0.5 * threshold_m
    best = None
    best_score = 0
    for i in range(count):
        ay, ah = points[i * last // (count - 1)]
        for j in range(i + 1, count):
            by, bh = points[j * last // (count - 1)]
            if by - ay < min_span_m or by - ay <= 0.0:
                continue
            slope = (bh - ah) / (by - ay)
            line = (ah - slope * ay, slope)
            above = _above(points, line)
            # excess = above (row) or -above (groove); +1 within +-half of
            # the line, -2 beyond half on the non-target side.
            near = sum(1 for a in above if -half <= a <= half)
            if groove:
                beyond = sum(1 for a in above if a > half)
            else:
                beyond = sum(1 for a in above if a < -half)
            score = near - _NON_TARGET_SIDE_PENALTY * beyond
            if best is None or score > best_score:
                best = line
                best_score = score
    return best


def _least_squares(points, mask):
    count = sum_y = sum_h = 0.0
    for (y, height), used in zip(points, mask):
        if used:
            count += 1.0
            sum_y += y
            sum_h += height
    mean_y = sum_y / count
    mean_h = sum_h / count
    s_yy = s_yh = 0.0
    for (y, height), used in zip(points, mask):
        if used:
            dy = y - mean_y
            s_yy += dy * dy
            s_yh += dy * (height - mean_h)
    slope = s_yh / s_yy if s_yy > count * _MIN_SPREAD_M * _MIN_SPREAD_M else 0.0
    return (mean_h - slope * mean_y, slope)


def fit_soil_line(points, groove, threshold_m):
    """The robust soil line (centre height, slope), or None with too few soil points."""
    if len(points) < MIN_SOIL_POINTS:
        return None
    soil = _consensus_line(points, groove, threshold_m)
    if soil is None:
        soil = _least_squares(points, [True] * len(points))
    soil_mask = [False] * len(points)
    for _ in range(_MAX_REFITS):
        next_mask = [e <= threshold_m for e in _excess(points, soil, groove)]
        if sum(next_mask) < MIN_SOIL_POINTS:
            return None
        if next_mask == soil_mask:
            break
        soil_mask = next_mask
        soil = _least_squares(points, soil_mask)
    return soil


def _crossing_y(outside, outside_excess, inside, inside_excess, threshold_m):
    fraction = (threshold_m - outside_excess) / (inside_excess - outside_excess)
    return outside[0] + fraction * (inside[0] - outside[0])


def _candidate(profile, excess, first, last, threshold_m, config):
    """(centre_y_m, area_m2, plausible) of the run of target points first..last."""
    right = profile[first][0]
    if first > 0 and excess[first - 1] <= threshold_m:
        right = _crossing_y(profile[first - 1], excess[first - 1], profile[first], excess[first],
                            threshold_m)
    left = profile[last][0]
    if last + 1 < len(profile) and excess[last + 1] <= threshold_m:
        left = _crossing_y(profile[last + 1], excess[last + 1], profile[last], excess[last],
                           threshold_m)
    centre = 0.5 * (right + left)
    width = left - right
    area = 0.0
    target_points = 0
    previous_y, previous_beyond = right, 0.0
    for i in range(first, last + 1):
        beyond = excess[i] - threshold_m if excess[i] > threshold_m else 0.0
        area += 0.5 * (previous_beyond + beyond) * (profile[i][0] - previous_y)
        target_points += 1 if excess[i] > threshold_m else 0
        previous_y, previous_beyond = profile[i][0], beyond
    area += 0.5 * previous_beyond * (left - previous_y)
    plausible = (target_points >= config.min_points
                 and not (width < config.min_width_mm * _M_PER_MM
                          or width > config.max_width_mm * _M_PER_MM)
                 and not abs(centre) > config.window_mm * _M_PER_MM)
    return centre, area, plausible


def detect_target(profile, config):
    """The centre of the plausible target with the largest area (m), or None."""
    if not profile:
        return None
    groove = config.mode == "groove"
    threshold_m = config.threshold_mm * _M_PER_MM
    soil = fit_soil_line(profile, groove, threshold_m)
    if soil is None:
        return None
    excess = _excess(profile, soil, groove)
    max_gap_m = config.max_gap_mm * _M_PER_MM
    best = None  # (centre, area) of the largest plausible candidate
    runs = []
    run_first = run_last = None
    for i, e in enumerate(excess):
        if e <= threshold_m:
            continue
        if run_first is not None and profile[i][0] - profile[run_last][0] > max_gap_m:
            runs.append((run_first, run_last))
            run_first = None
        if run_first is None:
            run_first = i
        run_last = i
    if run_first is not None:
        runs.append((run_first, run_last))
    for first, last in runs:
        centre, area, plausible = _candidate(profile, excess, first, last, threshold_m, config)
        if plausible and (best is None or area > best[1]):
            best = (centre, area)
    return None if best is None else best[0]


def valve_voltage_v(error_m, config):
    error_mm = error_m * _MM_PER_M
    if abs(error_mm) <= config.deadband_mm:
        return 0.0
    magnitude = config.gain_v_per_mm * abs(error_mm)
    magnitude = config.v_min_v if magnitude < config.v_min_v else (
        config.v_max_v if config.v_max_v < magnitude else magnitude)
    return math.copysign(magnitude, error_mm)


class Controller:
    """Configuration plus the moving-average history; one step per face."""

    def __init__(self, config):
        self.config = config
        # rowguide's ring: slot order, not arrival order, is the summation order
        self._values = [0.0] * config.moving_average
        self._size = 0
        self._next = 0
        self._last_voltage_v = 0.0

    def _mean(self):
        total = 0.0
        for value in self._values[:self._size]:
            total += value
        return total / float(self._size)

    def step(self, samples):
        """(voltage_v, target_y_m, target_found) for one face's
        (t_s, angle_rad, range_m, valid) samples."""
        target = detect_target(build_profile(samples, self.config.mount_height_m), self.config)
        if target is not None:
            self._values[self._next] = target
            self._next = (self._next + 1) % len(self._values)
            self._size = min(self._size + 1, len(self._values))
            voltage = valve_voltage_v(self._mean(), self.config)
            found = True
        else:
            # The history is kept: a lost face is no evidence the target moved.
            voltage = self._last_voltage_v if self.config.lost_target == "hold" else 0.0
            target = 0.0
            found = False
        self._last_voltage_v = voltage
        return voltage, target, found

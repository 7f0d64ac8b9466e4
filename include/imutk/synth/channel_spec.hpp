#pragma once
// Text forms of generator inputs, as the imu-synth command takes them:
//   channel spec   "gx:white=0.005,flicker=0.002,rw=1e-4,bias=0.1,units=deg/s"
//   preset         "mpu6050-6axis": gx gy gz [deg/s], ax ay az [m/s^2] with gravity on az
//   duration       "43200", "43200s", "30min", "12h", "2d"
#include <string>
#include <string_view>
#include <vector>

#include "imutk/synth/generator.hpp"

namespace imutk::synth {

// Keys (all optional; values in the channel's units u and seconds):
//   units=TEXT  bias=u  white|N=u*sqrt(s)  flicker|B=u  rw|random_walk|K=u/sqrt(s)  quant|quantization|Q=u*s
//   ramp|R=u/s  gm_sigma=u  gm_tau=s  lsb=u  sine=u sine_hz=Hz (a sinusoid)
// Throws UsageError naming the spec and the offending key or value.
[[nodiscard]] ChannelSpec parse_channel_spec(std::string_view text);

// The channels of a named preset; throws UsageError listing the known presets.
[[nodiscard]] std::vector<ChannelSpec> preset_channels(std::string_view name);
[[nodiscard]] std::vector<std::string> preset_names();

// Seconds from a number with an optional unit suffix s, min, h or d; throws UsageError.
[[nodiscard]] double parse_duration(std::string_view text);

}  // namespace imutk::synth

// GRBL 1.1's status (error) and alarm numbers with their meanings, worded as GRBL's own
// doc/csv tables word them. One table each, used by the simulator (what it answers) and by the
// streamer (what it tells the user). Stable numbers: they are GRBL's own.
#pragma once

namespace burin::machine {

// GRBL 1.1's LINE_BUFFER_SIZE: bytes of one line including its terminator, so a line (spaces
// and comments removed) holds at most kGrblMaxLineChars characters; one more is error 11.
inline constexpr int kGrblLineBuffer = 80;
inline constexpr int kGrblMaxLineChars = kGrblLineBuffer - 1;

enum class GrblStatus : int {
  ok = 0,
  expected_command_letter = 1,
  bad_number_format = 2,
  invalid_statement = 3,  // unknown '$' command
  negative_value = 4,
  setting_disabled = 5,  // homing not enabled
  setting_step_pulse_min = 6,
  setting_read_fail = 7,
  idle_error = 8,      // '$' command only valid when idle
  system_gc_lock = 9,  // G-code locked out during alarm
  soft_limit_error = 10,
  overflow = 11,  // line longer than kGrblMaxLineChars
  max_step_rate_exceeded = 12,
  check_door = 13,
  line_length_exceeded = 14,
  travel_exceeded = 15,
  invalid_jog_command = 16,
  setting_disabled_laser = 17,
  unsupported_command = 20,
  modal_group_violation = 21,
  undefined_feed_rate = 22,
  command_value_not_integer = 23,
  axis_command_conflict = 24,
  word_repeated = 25,
  no_axis_words = 26,
  invalid_line_number = 27,
  value_word_missing = 28,
  unsupported_coord_sys = 29,
  g53_invalid_motion_mode = 30,
  axis_words_exist = 31,
  no_axis_words_in_plane = 32,
  invalid_target = 33,
  arc_radius_error = 34,
  no_offsets_in_plane = 35,
  unused_words = 36,
  g43_dynamic_axis_error = 37,
  max_value_exceeded = 38,
};

enum class GrblAlarm : int {
  hard_limit = 1,
  soft_limit = 2,
  abort_cycle = 3,  // reset while in motion
  probe_fail_initial = 4,
  probe_fail_contact = 5,
  homing_fail_reset = 6,
  homing_fail_door = 7,
  homing_fail_pulloff = 8,
  homing_fail_approach = 9,
};

const char* describe(GrblStatus status);  // "unknown error" if not in GRBL's table
const char* describe(GrblAlarm alarm);    // "unknown alarm" if not in GRBL's table

// The streamer's spelling, by number (error:N, ALARM:N as read off the wire).
inline const char* grbl_error_description(int code) {
  return describe(static_cast<GrblStatus>(code));
}
inline const char* grbl_alarm_description(int code) {
  return describe(static_cast<GrblAlarm>(code));
}

}  // namespace burin::machine

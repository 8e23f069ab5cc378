// HP 7475A as a serial device: 1024-byte buffer, XON/XOFF or RTS/CTS handshake, ESC .
// device-control instructions answered out of band with the true buffer state, one instruction
// executed at a time.
#pragma once
#include <string>
#include <vector>

#include "burin/sim/device.hpp"
#include "burin/sim/hpgl_interpreter.hpp"
#include "motion_queue.hpp"

namespace burin::sim {

// I/O errors as ESC.E reports them (stable: HP 7475A's own numbers).
enum class HpglIoError : int {
  none = 0,
  invalid_escape = 11,       // invalid byte after ESC .
  invalid_device_byte = 12,  // invalid byte while parsing a device-control instruction
  framing = 15,              // framing, parity or overrun error (fault injection)
  buffer_overflow = 16,      // a byte arrived while the buffer was full
};

class HpglDevice : public Device {
 public:
  static constexpr char kXon = 0x11, kXoff = 0x13, kEsc = 0x1b;

  HpglDevice(const MachineProfile& profile, const Faults& faults, double speed);
  void receive(std::string_view bytes, double now) override;
  void advance(double now) override;
  bool idle() const override;
  bool holding_off() const override { return hold_; }
  int rx_free() const override { return capacity_ - static_cast<int>(buffer_.size()); }

 private:
  void device_control(char op, const std::string& params, double now);
  void flow_control(double now);
  void reply(const std::string& text, double now);  // CR-terminated answer
  void end_line();  // a LF left the buffer: line counting and line-numbered faults

  HpglInterpreter hpgl_;
  MotionQueue motion_;
  std::string buffer_;  // HP-GL bytes not yet taken by the interpreter
  int capacity_;
  int xoff_level_, xon_level_;  // free bytes below which the host is stopped / above: goes on
  bool hold_ = false;           // the handshake tells the host to stop (XOFF sent / CTS low)
  // ESC . parsing: 0 none, 1 got ESC, 2 got ESC ., 3 reading parameters of op_
  int esc_state_ = 0;
  char esc_op_ = 0;
  std::string esc_params_;
  int io_error_ = 0;
  long line_ = 1;  // line the next instruction belongs to (LF-counted)
  bool garble_next_ = false;
};

}  // namespace burin::sim

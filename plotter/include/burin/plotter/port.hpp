// A serial link to a plotter, in the style of libserialport: an opaque handle, every call
// returns a status code (stable numbers, description table) and leaves a readable message in
// last_error(). Two backends behind one interface:
//   - libserialport, for real devices (/dev/ttyUSB*, /dev/ttyACM*, /dev/serial/by-id/* symlinks
//     resolved with realpath first, which libserialport 0.1.1 does not do);
//   - POSIX termios, for pseudo-terminals (the simulator, socat pairs): libserialport 0.1.1
//     refuses ptys ("Device not found"; its open calls TIOCMGET, which ptys reject).
// The choice is automatic (open_port); OpenResult::note says which one was taken and why.
// An unplugged device or a closed far end shows up as PortStatus::disconnected (POLLHUP / EIO),
// never as a slow reply.
#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "burin/machine/flow.hpp"

namespace burin::plotter {

enum class PortStatus : int {
  ok = 0,
  timeout = 1,            // nothing could be read / written within the time limit
  disconnected = 2,       // POLLHUP, POLLERR or EIO: device unplugged or far end closed
  not_found = 3,          // no such device path
  permission_denied = 4,  // EACCES: user not in group dialout?
  busy = 5,               // EBUSY / locked by another process
  bad_config = 6,         // baud rate or flow control rejected by the driver
  io_error = 7,           // any other system error (message has errno text)
  not_open = 8,           // call on a closed port
  not_a_tty = 9,          // the path exists but is not a terminal device
};
const char* port_status_description(PortStatus status);

enum class PortBackend { automatic, libserialport, termios };
const char* port_backend_name(PortBackend backend);

struct PortSettings {
  std::string path;   // as the user gave it; symlinks are resolved by open_port
  int baud = 115200;  // bits per second, 8N1
  machine::Flow flow = machine::Flow::none;  // the handshake the port driver applies
  PortBackend backend = PortBackend::automatic;
};

class Port {
 public:
  virtual ~Port() = default;
  Port(const Port&) = delete;
  Port& operator=(const Port&) = delete;

  // Waits at most timeout_ms for input, then reads what is there (up to capacity bytes).
  // ok with *got > 0; timeout with *got == 0; disconnected when the device went away.
  virtual PortStatus read(char* buffer, std::size_t capacity, int timeout_ms, std::size_t* got) = 0;
  // Writes all of bytes. Waits while the driver's buffer is full (XOFF, CTS low), at most
  // timeout_ms in total (negative: no limit, still returns on disconnect).
  virtual PortStatus write(std::string_view bytes, int timeout_ms) = 0;
  // Waits until the bytes written were sent on the wire (tcdrain / sp_drain).
  virtual PortStatus drain() = 0;
  // Discards unread input and unsent output (tcflush / sp_flush).
  virtual PortStatus flush() = 0;
  // Releases the device; further calls return not_open. Also done by the destructor.
  virtual void close() = 0;

  PortBackend backend() const { return backend_; }
  const std::string& path() const { return path_; }  // resolved device path
  const std::string& last_error() const { return last_error_; }

 protected:
  Port(PortBackend backend, std::string path) : backend_(backend), path_(std::move(path)) {}
  PortBackend backend_;
  std::string path_;
  std::string last_error_;
};

struct OpenResult {
  std::unique_ptr<Port> port;  // null unless status == ok
  PortStatus status = PortStatus::ok;
  std::string message;  // what went wrong, naming the path
  std::string note;     // which backend was chosen and why (for --verbose)
};
OpenResult open_port(const PortSettings& settings);

// True when path (after realpath) is a Unix98 pseudo-terminal slave (/dev/pts/N).
bool is_pseudo_terminal(const std::string& resolved_path);

struct PortInfo {
  std::string path;                // /dev/ttyUSB0
  std::string description;         // libserialport's description ("FT232R USB UART - FT232R ...")
  std::string transport;           // "usb", "native", "bluetooth"
  int usb_vid = -1, usb_pid = -1;  // -1 unless transport is usb
  std::string manufacturer, product, serial;
  std::vector<std::string> by_id;  // /dev/serial/by-id/* links pointing at path
};
// Lists serial ports via sp_list_ports. Returns ok (possibly with an empty list) or io_error
// with *message set.
PortStatus list_ports(std::vector<PortInfo>* ports, std::string* message);

}  // namespace burin::plotter

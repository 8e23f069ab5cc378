// libserialport backend for real serial devices, and port listing (sp_list_ports).
// libserialport opens and configures the device; I/O then goes through the descriptor it
// holds (sp_get_port_handle), so hang-up detection is the same poll(2) as the termios backend.
#include <fcntl.h>
#include <libserialport.h>
#include <limits.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "fd_port.hpp"
#include "port_backends.hpp"

namespace burin::plotter::detail {

namespace {

std::string sp_message() {
  char* text = sp_last_error_message();
  std::string s = text ? text : "unknown error";
  if (text) sp_free_error_message(text);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

class SerialPort final : public FdPort {
 public:
  SerialPort(std::string path, sp_port* port, int fd)
      : FdPort(PortBackend::libserialport, std::move(path), fd), port_(port) {}
  ~SerialPort() override { close(); }
  void close() override {
    if (!port_) return;
    release_exclusive();
    sp_close(port_);
    sp_free_port(port_);
    port_ = nullptr;
    fd_ = -1;
  }

 private:
  sp_port* port_;
};

sp_flowcontrol sp_flow(machine::Flow flow) {
  switch (flow) {
    case machine::Flow::xon_xoff:
      return SP_FLOWCONTROL_XONXOFF;
    case machine::Flow::rts_cts:
      return SP_FLOWCONTROL_RTSCTS;
    case machine::Flow::none:
      break;
  }
  return SP_FLOWCONTROL_NONE;
}

std::string text_or_empty(const char* s) {
  return s ? s : "";
}

}  // namespace

OpenResult open_libserialport(const std::string& resolved, const PortSettings& settings) {
  OpenResult result;
  sp_port* port = nullptr;
  if (sp_get_port_by_name(resolved.c_str(), &port) != SP_OK) {
    result.status = PortStatus::not_found;
    result.message = resolved + ": libserialport: " + sp_message();
    return result;
  }
  if (sp_open(port, SP_MODE_READ_WRITE) != SP_OK) {
    const int err = errno;
    result.status = err ? status_from_open_errno(err) : PortStatus::io_error;
    result.message = resolved + ": libserialport cannot open it: " + sp_message();
    sp_free_port(port);
    return result;
  }
  const bool configured =
      sp_set_baudrate(port, settings.baud) == SP_OK && sp_set_bits(port, 8) == SP_OK &&
      sp_set_parity(port, SP_PARITY_NONE) == SP_OK && sp_set_stopbits(port, 1) == SP_OK &&
      sp_set_flowcontrol(port, sp_flow(settings.flow)) == SP_OK;
  int fd = -1;
  if (!configured || sp_get_port_handle(port, &fd) != SP_OK || fd < 0) {
    result.status = PortStatus::bad_config;
    result.message = resolved + ": cannot configure " + std::to_string(settings.baud) +
                     " baud 8N1: " + sp_message();
    sp_close(port);
    sp_free_port(port);
    return result;
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  result.port = std::make_unique<SerialPort>(resolved, port, fd);
  return result;
}

}  // namespace burin::plotter::detail

namespace burin::plotter {

PortStatus list_ports(std::vector<PortInfo>* ports, std::string* message) {
  ports->clear();
  sp_port** list = nullptr;
  if (sp_list_ports(&list) != SP_OK) {
    if (message) *message = "cannot list serial ports: " + detail::sp_message();
    return PortStatus::io_error;
  }
  for (sp_port** p = list; *p; ++p) {
    PortInfo info;
    info.path = detail::text_or_empty(sp_get_port_name(*p));
    info.description = detail::text_or_empty(sp_get_port_description(*p));
    const sp_transport transport = sp_get_port_transport(*p);
    info.transport = transport == SP_TRANSPORT_USB         ? "usb"
                     : transport == SP_TRANSPORT_BLUETOOTH ? "bluetooth"
                                                           : "native";
    if (transport == SP_TRANSPORT_USB) {
      sp_get_port_usb_vid_pid(*p, &info.usb_vid, &info.usb_pid);
      info.manufacturer = detail::text_or_empty(sp_get_port_usb_manufacturer(*p));
      info.product = detail::text_or_empty(sp_get_port_usb_product(*p));
      info.serial = detail::text_or_empty(sp_get_port_usb_serial(*p));
    }
    ports->push_back(std::move(info));
  }
  sp_free_port_list(list);
  // Stable names users can put in a profile: /dev/serial/by-id/* links to each port.
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/serial/by-id", ec)) {
    const auto target = std::filesystem::canonical(entry.path(), ec);
    if (ec) continue;
    for (PortInfo& info : *ports)
      if (info.path == target.string()) info.by_id.push_back(entry.path().string());
  }
  return PortStatus::ok;
}

}  // namespace burin::plotter

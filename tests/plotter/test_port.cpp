// Ports: automatic backend choice, symlink resolution, clear errors, hang-up detection,
// libserialport listing and its refusal of ptys.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "burin/plotter/port.hpp"
#include "fake_devices.hpp"

namespace bp = burin::plotter;

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("burin-port-" + std::to_string(::getpid()) + "-" + name))
      .string();
}
}  // namespace

TEST(Port, MissingDeviceIsNotFoundWithThePathInTheMessage) {
  const bp::OpenResult r = bp::open_port({"/dev/ttyUSB-burin-missing", 115200});
  EXPECT_EQ(r.status, bp::PortStatus::not_found);
  EXPECT_EQ(r.port, nullptr);
  EXPECT_NE(r.message.find("/dev/ttyUSB-burin-missing"), std::string::npos) << r.message;
  EXPECT_STREQ(bp::port_status_description(r.status), "no such serial device");
}

TEST(Port, MissingDeviceThroughLibserialportIsAClearError) {
  bp::PortSettings s{"/dev/ttyUSB-burin-missing", 115200};
  s.backend = bp::PortBackend::libserialport;
  const bp::OpenResult r = bp::open_port(s);
  EXPECT_EQ(r.status, bp::PortStatus::not_found);
  EXPECT_NE(r.message.find("/dev/ttyUSB-burin-missing"), std::string::npos) << r.message;
}

TEST(Port, RegularFileIsRejectedAsNotASerialDevice) {
  const std::string file = temp_path("file");
  std::ofstream(file) << "not a tty";
  const bp::OpenResult r = bp::open_port({file, 115200});
  EXPECT_EQ(r.status, bp::PortStatus::not_a_tty);
  EXPECT_NE(r.message.find(file), std::string::npos);
  std::filesystem::remove(file);
}

TEST(Port, UnsupportedBaudIsABadConfig) {
  burin::test::PtyPair pty;
  const bp::OpenResult r = bp::open_port({pty.slave_path(), 12345});
  EXPECT_EQ(r.status, bp::PortStatus::bad_config);
  EXPECT_NE(r.message.find("12345"), std::string::npos) << r.message;
}

TEST(Port, PtyGetsTheTermiosBackendAutomaticallyAndSaysWhy) {
  burin::test::PtyPair pty;
  EXPECT_TRUE(bp::is_pseudo_terminal(pty.slave_path()));
  const bp::OpenResult r = bp::open_port({pty.slave_path(), 115200});
  ASSERT_EQ(r.status, bp::PortStatus::ok) << r.message;
  EXPECT_EQ(r.port->backend(), bp::PortBackend::termios);
  EXPECT_NE(r.note.find("termios"), std::string::npos);
  EXPECT_NE(r.note.find("pseudo-terminal"), std::string::npos);
  // Bytes go both ways.
  ASSERT_EQ(r.port->write("hello\n", 1000), bp::PortStatus::ok);
  char buf[16];
  ASSERT_EQ(::read(pty.master(), buf, sizeof buf), 6);
  ASSERT_EQ(::write(pty.master(), "ok\r\n", 4), 4);
  std::size_t got = 0;
  ASSERT_EQ(r.port->read(buf, sizeof buf, 1000, &got), bp::PortStatus::ok);
  EXPECT_EQ(std::string(buf, got), "ok\r\n");
}

TEST(Port, Libserialport011RefusesPtysWhichIsWhyTermiosExists) {
  burin::test::PtyPair pty;
  bp::PortSettings s{pty.slave_path(), 115200};
  s.backend = bp::PortBackend::libserialport;
  const bp::OpenResult r = bp::open_port(s);
  EXPECT_NE(r.status, bp::PortStatus::ok);
  EXPECT_NE(r.message.find("libserialport"), std::string::npos) << r.message;
}

TEST(Port, SymlinkIsResolvedLikeSerialById) {
  burin::test::PtyPair pty;
  const std::string link = temp_path("by-id-link");
  std::filesystem::remove(link);
  std::filesystem::create_symlink(pty.slave_path(), link);
  const bp::OpenResult r = bp::open_port({link, 115200});
  ASSERT_EQ(r.status, bp::PortStatus::ok) << r.message;
  EXPECT_EQ(r.port->path(), pty.slave_path());
  EXPECT_NE(r.note.find(link + " -> " + pty.slave_path()), std::string::npos) << r.note;
  std::filesystem::remove(link);
}

TEST(Port, UnplugIsADistinctStatusNotASlowReply) {
  burin::test::PtyPair pty;
  bp::OpenResult r = bp::open_port({pty.slave_path(), 115200});
  ASSERT_EQ(r.status, bp::PortStatus::ok) << r.message;
  pty.close_master();
  char buf[16];
  std::size_t got = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const bp::PortStatus s = r.port->read(buf, sizeof buf, 2000, &got);
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_EQ(s, bp::PortStatus::disconnected) << r.port->last_error();
  EXPECT_LT(waited, std::chrono::milliseconds(1000));  // noticed at once, not after the timeout
  EXPECT_EQ(r.port->write("G0 X1\n", 1000), bp::PortStatus::disconnected);
}

TEST(Port, ClosedPortSaysNotOpen) {
  burin::test::PtyPair pty;
  bp::OpenResult r = bp::open_port({pty.slave_path(), 115200});
  ASSERT_EQ(r.status, bp::PortStatus::ok);
  r.port->close();
  EXPECT_EQ(r.port->write("x", 10), bp::PortStatus::not_open);
  EXPECT_EQ(r.port->flush(), bp::PortStatus::not_open);
}

TEST(Port, ListingWorksAndNamesDevices) {
  std::vector<bp::PortInfo> ports;
  std::string message;
  ASSERT_EQ(bp::list_ports(&ports, &message), bp::PortStatus::ok) << message;
  for (const bp::PortInfo& p : ports) {
    EXPECT_EQ(p.path.rfind("/dev/", 0), 0u) << p.path;
    EXPECT_TRUE(p.transport == "usb" || p.transport == "native" || p.transport == "bluetooth");
    if (p.transport != "usb") {
      EXPECT_EQ(p.usb_vid, -1);
    }
  }
}

#pragma once
// The firmware as a child process speaking the link over two pipes: the
// image under qemu-system-arm (mps2-an500), under qemu-aarch64, or the host
// build of the Linux image (native). `sextant pil` flies one mission on it;
// `sextant bench soak --target` flies many in a row on one running image.
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sextant/beacon/host/scenario_file.hpp"
#include "sextant/beacon/host/sim_board.hpp"
#include "sextant/link/frame.hpp"
#include "sextant/link/messages.hpp"

namespace sextant::cli {

struct RemoteOptions {
  double timeout_s = 120.0;  // the longest wait for one answer
  // Keep the image running between missions: start() spawns it only once,
  // stop() ends nothing (the next start's hello begins the next mission),
  // and shutdown() ends it. Otherwise every start spawns and stop shuts down.
  bool keep_alive = false;
  // Collect the child's stderr (the M7 image's semihosting: its stack report
  // at exit) instead of passing it through.
  bool capture_stderr = false;
  // The planning deadline per cycle sent with each hello, on the image's
  // planning clock; 0: none sent, the image's profile keeps its own.
  std::uint64_t plan_budget_us = 0;
  // The application the image must run (its hello_ack's name): start()
  // refuses another, naming both, before any tick. An image whose ack names
  // none was built before the names and runs beacon.
  std::string application = "beacon";
};

class RemoteFirmware final : public beacon::host::FirmwareEndpoint {
 public:
  // `mission`: the bytes of the mission codec, uploaded before every hello
  // (empty: none, for an application that takes no missions).
  RemoteFirmware(std::vector<std::string> argv, std::string target, std::vector<std::uint8_t> mission,
                 RemoteOptions options);
  ~RemoteFirmware() override;
  RemoteFirmware(const RemoteFirmware&) = delete;
  RemoteFirmware& operator=(const RemoteFirmware&) = delete;

  void start(std::uint64_t seed, std::uint32_t max_steps) override;
  beacon::host::CycleOutput cycle(const link::TickMsg& tick) override;
  void stop() override;
  nlohmann::json describe() const override;

  // What the image said it runs in its last hello_ack (beacon and mcu for
  // an image that names neither).
  [[nodiscard]] std::string application() const;
  [[nodiscard]] std::string profile() const;
  // Sends the shutdown, waits for the image to exit 0 (throws otherwise).
  void shutdown();
  // What the image wrote on stderr (capture_stderr, after shutdown).
  [[nodiscard]] const std::string& child_stderr() const { return child_stderr_; }

 private:
  bool upload();
  void spawn();
  void kill_child();
  template <typename Message>
  void send(const Message& m);
  void write_all(const std::uint8_t* data, std::size_t size);
  link::Frame wait_for(link::MessageType type, const char* what);
  void drain_stderr();

  std::vector<std::string> argv_;
  std::string target_;
  std::vector<std::uint8_t> mission_;
  RemoteOptions options_;
  pid_t pid_ = -1;
  int to_child_ = -1;
  int from_child_ = -1;
  int stderr_child_ = -1;
  std::string child_stderr_;
  std::uint16_t sequence_ = 0;
  link::FrameDecoder decoder_;
  link::DecoderStats stats_{};
  link::HelloAckMsg ack_{};
  beacon::host::CycleOutput pending_;
};

// The image the README's build makes for `target` (build/<preset>/...),
// found from the running `sextant`'s own path.
std::filesystem::path default_firmware(const std::string& target);
// `path` (or the default when empty), checked to exist: InputError naming
// the preset to build otherwise.
std::filesystem::path firmware_image(const std::string& target, const std::string& path,
                                     const std::string& application = "beacon");
// How to start the image: the emulator's command line, or the image itself.
// The M7 image runs under qemu's -icount shift=0: virtual time advances by
// 1 ns per instruction executed, so the image's board timer (its planning
// clock) counts instructions (plan_instructions.hpp) and a planning deadline
// on it falls at the same instruction in every run, whatever the machine's load.
std::vector<std::string> emulator_command(const std::string& target, const std::filesystem::path& firmware);
// The scenario as the images' mission upload; InputError (exit 3) naming the
// capacity when the images' profile cannot hold it.
std::vector<std::uint8_t> mission_for_images(const beacon::host::ScenarioFile& file);

}  // namespace sextant::cli

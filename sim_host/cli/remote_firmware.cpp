#include "remote_firmware.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "io/input_error.hpp"
#include "sextant/beacon/firmware_profiles.hpp"
#include "sextant/beacon/mission_codec.hpp"
#include "sextant/link/mission_upload.hpp"

namespace sextant::cli {

namespace fs = std::filesystem;

RemoteFirmware::RemoteFirmware(std::vector<std::string> argv, std::string target, std::vector<std::uint8_t> mission,
                               RemoteOptions options)
    : argv_(std::move(argv)), target_(std::move(target)), mission_(std::move(mission)), options_(std::move(options)) {}

RemoteFirmware::~RemoteFirmware() { kill_child(); }

void RemoteFirmware::start(std::uint64_t seed, std::uint32_t max_steps) {
  if (pid_ < 0) spawn();
  const bool uploaded = upload();
  send(link::HelloMsg{seed, max_steps, options_.plan_budget_us});
  link::Frame f = wait_for(link::MessageType::hello_ack, "hello_ack");
  if (link::decode(f, ack_) != Status::ok) throw std::runtime_error("pil: malformed hello_ack from the firmware");
  if (ack_.protocol_version != link::kProtocolVersion) {
    throw std::runtime_error("pil: firmware speaks link protocol " + std::to_string(ack_.protocol_version) +
                             ", the host " + std::to_string(link::kProtocolVersion));
  }
  if (application() != options_.application) {
    throw std::runtime_error("pil: the firmware runs the " + application() + " application (profile " + profile() +
                             "), not " + options_.application + ": give --firmware the " + options_.application +
                             " image");
  }
  if (!uploaded)
    throw std::runtime_error("pil: the firmware refused the mission: " +
                             std::string(link::to_string(link::MissionResult::not_supported)));
}

std::string RemoteFirmware::application() const {
  return ack_.application[0] != '\0' ? std::string(ack_.application.data()) : std::string("beacon");
}
std::string RemoteFirmware::profile() const {
  return ack_.profile[0] != '\0' ? std::string(ack_.profile.data()) : std::string("mcu");
}

beacon::host::CycleOutput RemoteFirmware::cycle(const link::TickMsg& tick) {
  pending_ = {};
  send(tick);
  for (;;) {
    link::Frame f = wait_for(link::MessageType::command, "command");
    link::CommandMsg cmd;
    if (link::decode(f, cmd) != Status::ok) throw std::runtime_error("pil: malformed command from the firmware");
    if (cmd.step != tick.step) continue;  // an answer to an older (repeated) tick
    beacon::host::CycleOutput out = std::move(pending_);
    out.command = cmd;
    return out;
  }
}

void RemoteFirmware::stop() {
  if (!options_.keep_alive) shutdown();
}

void RemoteFirmware::shutdown() {
  if (pid_ < 0) return;
  std::array<std::uint8_t, link::kMaxFrameSize> buf{};
  const std::size_t n = link::encode_shutdown(sequence_++, buf);
  write_all(buf.data(), n);
  ::close(to_child_);
  to_child_ = -1;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (::waitpid(pid_, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill_child();
      throw std::runtime_error("pil: the firmware did not exit after shutdown");
    }
    ::usleep(10000);
  }
  pid_ = -1;
  drain_stderr();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("pil: the firmware ended with status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)));
  }
}

nlohmann::json RemoteFirmware::describe() const {
  return {
      {"application", application()},
      {"profile", profile()},
      {"planner", "adaptive"},
      {"particles", ack_.particles},
      {"obs_samples", ack_.obs_samples},
      {"depth", ack_.depth},
      {"workspace_bytes", ack_.workspace_bytes},
      {"where", target_},
      {"link",
       {{"frames", stats_.frames}, {"crc_errors", stats_.crc_errors}, {"bytes_discarded", stats_.bytes_discarded}}}};
}

// Sends the mission in chunks and waits for the firmware's one answer.
// False when the image takes no missions: start() then asks its hello_ack
// which application it runs, the likelier mistake to report.
bool RemoteFirmware::upload() {
  if (mission_.empty()) return true;
  const std::size_t chunks = link::mission_chunk_count(mission_.size());
  if (chunks == 0) throw std::runtime_error("pil: the mission does not fit an upload");
  for (std::size_t i = 0; i < chunks; ++i) send(link::mission_chunk(mission_, beacon::kMissionFormat, 1, i));
  link::MissionAckMsg ack;
  if (link::decode(wait_for(link::MessageType::mission_ack, "mission_ack"), ack) != Status::ok) {
    throw std::runtime_error("pil: malformed mission_ack from the firmware");
  }
  if (ack.result == link::MissionResult::accepted) return true;
  if (ack.result == link::MissionResult::not_supported) return false;
  std::string why = std::string("pil: the firmware refused the mission: ") + link::to_string(ack.result);
  if (ack.result == link::MissionResult::rejected_field) {
    const beacon::MissionField field = beacon::field_from_id(ack.field);
    why += ": " + beacon::host::mission_field_path(field, ack.index) + ": expected " +
           beacon::host::mission_field_range(field);
  }
  throw std::runtime_error(why);
}

void RemoteFirmware::spawn() {
  int in[2], out[2], err[2] = {-1, -1};
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pil: pipe failed");
  if (options_.capture_stderr && ::pipe(err) != 0) throw std::runtime_error("pil: pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("pil: fork failed");
  if (pid_ == 0) {
    ::dup2(in[0], STDIN_FILENO);
    ::dup2(out[1], STDOUT_FILENO);
    if (err[1] >= 0) ::dup2(err[1], STDERR_FILENO);
    for (int fd : {in[0], in[1], out[0], out[1], err[0], err[1]}) {
      if (fd >= 0) ::close(fd);
    }
    std::vector<char*> args;
    for (std::string& a : argv_) args.push_back(a.data());
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "pil: cannot run %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  to_child_ = in[1];
  from_child_ = out[0];
  if (err[1] >= 0) {
    ::close(err[1]);
    stderr_child_ = err[0];
    // Read as it comes (wait_for drains it), so a chatty child never blocks on a full pipe.
    ::fcntl(stderr_child_, F_SETFL, ::fcntl(stderr_child_, F_GETFL) | O_NONBLOCK);
  }
  ::signal(SIGPIPE, SIG_IGN);
}

void RemoteFirmware::drain_stderr() {
  if (stderr_child_ < 0) return;
  std::array<char, 512> buf{};
  for (;;) {
    const ssize_t n = ::read(stderr_child_, buf.data(), buf.size());
    if (n > 0) {
      child_stderr_.append(buf.data(), static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;
  }
}

void RemoteFirmware::kill_child() {
  if (to_child_ >= 0) ::close(to_child_);
  if (from_child_ >= 0) ::close(from_child_);
  to_child_ = from_child_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  if (stderr_child_ >= 0) {
    drain_stderr();
    ::close(stderr_child_);
    stderr_child_ = -1;
  }
}

template <typename Message>
void RemoteFirmware::send(const Message& m) {
  std::array<std::uint8_t, link::kMaxFrameSize> buf{};
  const std::size_t n = link::encode_message(m, sequence_++, buf);
  if (n == 0) throw std::runtime_error("pil: message does not fit a frame");
  write_all(buf.data(), n);
}

void RemoteFirmware::write_all(const std::uint8_t* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(to_child_, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("pil: the firmware stopped reading (it exited?)");
    done += static_cast<std::size_t>(n);
  }
}

// Reads frames until one of `type` arrives; telemetry and logs on the way
// are kept for the cycle's output. Fails after timeout_s without progress.
link::Frame RemoteFirmware::wait_for(link::MessageType type, const char* what) {
  std::array<std::uint8_t, 256> chunk{};
  link::Frame f;
  for (;;) {
    while (decoder_.next(f)) {
      stats_ = decoder_.stats();
      if (f.type == static_cast<std::uint8_t>(type)) return f;
      if (f.type == static_cast<std::uint8_t>(link::MessageType::telemetry)) {
        hal::StepRecord r;
        if (link::decode(f, r) == Status::ok) pending_.records.push_back(r);
      } else if (f.type == static_cast<std::uint8_t>(link::MessageType::log)) {
        link::LogMsg m;
        if (link::decode(f, m) == Status::ok) pending_.logs.emplace_back(m.text.data());
      }
    }
    drain_stderr();
    pollfd p{from_child_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(options_.timeout_s * 1000.0));
    if (ready == 0) {
      throw std::runtime_error(std::string("pil: no ") + what + " from the firmware within " +
                               std::to_string(options_.timeout_s) + " s");
    }
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("pil: poll failed");
    }
    const ssize_t n = ::read(from_child_, chunk.data(),
                             std::min(chunk.size(), link::FrameDecoder::kBufferSize - decoder_.buffered()));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("pil: the firmware exited before sending its ") + what);
    (void)decoder_.write(std::span<const std::uint8_t>(chunk.data(), static_cast<std::size_t>(n)));
  }
}

fs::path default_firmware(const std::string& target) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path build_root = self.parent_path().parent_path();
  if (target == "mps2-an500") return build_root / "cortex-m7" / "sextant_firmware_mps2_an500.elf";
  if (target == "aarch64") return build_root / "aarch64" / "sextant_firmware_linux";
  return self.parent_path() / "sextant_firmware_linux";
}

fs::path default_firmware(const std::string& target, const std::string& application) {
  fs::path image = default_firmware(target);
  if (application == "beacon") return image;
  const std::string extension = image.extension().string();
  image.replace_filename(image.stem().string() + "_" + application + extension);
  return image;
}

fs::path firmware_image(const std::string& target, const std::string& path, const std::string& application) {
  fs::path firmware = path.empty() ? default_firmware(target, application) : fs::path(path);
  if (!fs::is_regular_file(firmware)) {
    throw InputError(firmware.string() + ": firmware: expected the " + target + " image" +
                     (application == "beacon" ? std::string() : " of " + application) + " (build it: cmake --preset " +
                     (target == "mps2-an500" ? "cortex-m7"
                      : target == "aarch64"  ? "aarch64"
                                             : "host-debug") +
                     " && cmake --build --preset ...)");
  }
  return firmware;
}

std::vector<std::string> emulator_command(const std::string& target, const fs::path& firmware) {
  if (target == "mps2-an500") {
    // UART0 is the link on stdio; semihosting (panic messages, exit code) on stderr.
    std::vector<std::string> command = {"qemu-system-arm",
                                        "-M",
                                        "mps2-an500",
                                        "-cpu",
                                        "cortex-m7",
                                        "-display",
                                        "none",
                                        "-monitor",
                                        "none",
                                        "-serial",
                                        "stdio",
                                        "-chardev",
                                        "file,id=semihosting,path=/dev/stderr",
                                        "-semihosting-config",
                                        "enable=on,target=native,chardev=semihosting",
                                        "-kernel",
                                        firmware.string()};
    // Virtual time by instruction count, 2^0 ns per instruction; align=off: qemu does not
    // hold the guest back to keep virtual time near real time.
    command.insert(command.end() - 2, {"-icount", "shift=0,align=off"});
    return command;
  }
  if (target == "aarch64") return {"qemu-aarch64", "-L", "/usr/aarch64-linux-gnu", firmware.string()};
  return {firmware.string()};
}

std::vector<std::uint8_t> mission_for_images(const beacon::host::ScenarioFile& file) {
  // The images run the mcu profile, which holds fewer beacons and
  // obstacles than a scenario file may have: refused here, before any upload.
  const beacon::MissionCapacity& capacity = beacon::McuFirmware::kMissionCapacity;
  if (const beacon::MissionField over = beacon::over_capacity(file.scenario, capacity);
      over != beacon::MissionField::none) {
    const std::size_t held = over == beacon::MissionField::beacons     ? capacity.beacons
                             : over == beacon::MissionField::obstacles ? capacity.obstacles
                                                                       : capacity.actions;
    const std::size_t got = over == beacon::MissionField::beacons     ? file.scenario.model.beacons.size()
                            : over == beacon::MissionField::obstacles ? file.scenario.model.obstacles.size()
                                                                      : file.scenario.model.actions.size();
    throw InputError(file.source + ": " + beacon::limit(over).name + ": expected at most " + std::to_string(held) +
                     " entries (the capacity of the firmware images' " + beacon::McuFirmware::kName +
                     " profile), got " + std::to_string(got));
  }
  std::vector<std::uint8_t> mission(beacon::kMaxMissionBytes);
  mission.resize(beacon::encode_mission(file.scenario, mission));
  return mission;
}

}  // namespace sextant::cli

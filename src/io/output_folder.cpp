#include "armtraj/io/output_folder.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "armtraj/io/error.hpp"
#include "armtraj/io/process.hpp"

namespace fs = std::filesystem;

namespace armtraj::io {

namespace {
constexpr const char* kMarker = ".armtraj-results";
constexpr const char* kStagingPrefix = ".armtraj-staging-";
constexpr const char* kStagingTag = ".armtraj-staging";
/// After a signal, the program exits within this many seconds even if removing its staging folder is stuck.
constexpr int kCleanupSeconds = 3;

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
/// Folders of this process with a staging folder or new folders (for the signal cleanup); guarded by
/// registry_mutex().
std::set<OutputFolder*>& live_folders() {
  static std::set<OutputFolder*> s;
  return s;
}

std::string errno_text(int e) {
  return std::strerror(e);
}

/// Set by the signal cleanup: writers stop before creating anything more.
std::atomic<bool>& cancelled() {
  static std::atomic<bool> c{false};
  return c;
}

/// Once the program is being stopped, a writer waits here for the exit instead of creating files. Never called
/// with registry_mutex() held (the cleanup needs it).
void stop_if_cancelled() {
  while (cancelled().load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

/// An exclusive flock(2) on the destination folder while one run reads the marker and moves its files in:
/// concurrent runs (other processes) commit one after the other. Released when destroyed.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ < 0) throw OutputError(fmt::format("cannot open {}: {}", dir.string(), std::strerror(errno)));
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) {
        const int e = errno;
        ::close(fd_);
        throw OutputError(fmt::format("cannot lock {}: {}", dir.string(), std::strerror(e)));
      }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

/// Removes a staging folder with its tag file last, so that a folder left half-removed (a writer raced the
/// removal) still carries the tag and is removed as stale by a later run. Retries while entries reappear.
bool remove_staging(const fs::path& dir) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(dir, ec))) return true;
    std::size_t left = 0;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename() == kStagingTag) continue;
      std::error_code rm;
      fs::remove_all(it->path(), rm);
      ++left;
    }
    if (left == 0) {  // only the tag is left: remove it, then the folder, unless a writer raced us
      std::error_code rm;
      fs::remove(dir / kStagingTag, rm);
      if (fs::remove(dir, rm)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return false;
}

void fsync_dir(const fs::path& d) {
  const int fd = ::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

bool is_ancestor_or_self(const fs::path& a, const fs::path& b) {  // a is b or one of b's ancestors
  auto ia = a.begin(), ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib)
    if (ib == b.end() || *ia != *ib) return false;
  return true;
}

fs::path canonical_or_empty(const char* p) {
  if (!p || !*p) return {};
  std::error_code ec;
  auto c = fs::canonical(p, ec);
  return ec ? fs::path() : c;
}

/// The pid encoded in a staging folder's name, or 0.
pid_t staging_pid(const std::string& name) {
  if (name.rfind(kStagingPrefix, 0) != 0) return 0;
  const std::string rest = name.substr(std::strlen(kStagingPrefix));
  const auto dash = rest.find('-');
  try {
    std::size_t used = 0;
    const long v = std::stol(rest.substr(0, dash), &used);
    return used == dash && v > 0 ? static_cast<pid_t>(v) : 0;
  } catch (...) {
    return 0;
  }
}

void remove_stale_staging(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto name = it->path().filename().string();
    const pid_t pid = staging_pid(name);
    if (pid == 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;               // its run is still alive
    if (!fs::is_regular_file(it->path() / kStagingTag, ec)) continue;  // not one of ours
    remove_staging(it->path());
  }
}

/// The files a marker says armtraj owns: its `files` (the last run's, all present) and, after a run that died while
/// moving its files into place, its `pending` ones (each present or not).
std::vector<std::string> read_marker(const fs::path& marker, const std::string& origin) {
  std::ifstream f(marker);
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    const auto j = nlohmann::json::parse(ss.str());
    std::vector<std::string> files;
    const auto take = [&files](const nlohmann::json& list) {
      for (const auto& x : list) {
        const auto s = x.get<std::string>();
        if (s.empty() || s.find('/') != std::string::npos || s == "." || s == "..") throw std::invalid_argument(s);
        if (std::find(files.begin(), files.end(), s) == files.end()) files.push_back(s);
      }
    };
    take(j.at("files"));
    if (j.contains("pending")) take(j.at("pending"));
    return files;
  } catch (const std::exception&) {
    throw InputError(fmt::format("{}: its marker {} is not armtraj's (unreadable file list); choose another folder",
                                 origin, marker.string()));
  }
}
}  // namespace

namespace {
void write_bytes(const fs::path& path, std::string_view bytes, bool cancellable) {
  if (cancellable) stop_if_cancelled();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(fmt::format("cannot write {}: {}", path.string(), errno_text(errno)));
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    if (cancellable) stop_if_cancelled();
    const ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const int e = w < 0 ? errno : EIO;
      ::close(fd);
      throw OutputError(fmt::format("cannot write {}: {}", path.string(), errno_text(e)));
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    throw OutputError(fmt::format("cannot write {}: {}", path.string(), errno_text(e)));
  }
  if (::close(fd) != 0) throw OutputError(fmt::format("cannot write {}: {}", path.string(), errno_text(errno)));
}

/// Runs `f`, turning a std::filesystem error (a folder without search permission, …) into InputError naming the
/// destination: the user's path cannot be used.
template <class F>
auto inspecting(const std::string& origin, F&& f) {
  try {
    return f();
  } catch (const fs::filesystem_error& e) {
    throw InputError(fmt::format("{}: cannot inspect {} ({})", origin, e.path1().string(), e.code().message()));
  }
}
}  // namespace

void write_file_durable(const fs::path& path, std::string_view bytes) {
  write_bytes(path, bytes, true);
}

OutputFolder::OutputFolder(const std::string& dest, std::string origin) : origin_(std::move(origin)) {
  if (dest.empty()) throw InputError(fmt::format("{}: empty path, expected a folder", origin_));
  if (dest.find('\0') != std::string::npos) throw InputError(fmt::format("{}: contains a NUL byte", origin_));
  inspecting(origin_, [&] { resolve(dest); });
}

void OutputFolder::resolve(const std::string& dest) {
  std::error_code ec;
  fs::path abs = fs::absolute(dest, ec).lexically_normal();
  if (ec) throw InputError(fmt::format("{}: {}", origin_, ec.message()));
  if (abs.has_relative_path() && abs.filename().empty()) abs = abs.parent_path();  // "res/" → "res"
  const auto st = fs::symlink_status(abs, ec);
  if (!ec && fs::is_symlink(st)) {
    std::error_code e2;
    (void)fs::canonical(abs, e2);
    if (e2)
      throw InputError(
          fmt::format("{}: is a symbolic link that cannot be followed ({}), expected a folder", origin_, e2.message()));
  }
  dest_ = fs::weakly_canonical(abs, ec);
  if (ec) throw InputError(fmt::format("{}: cannot resolve the path ({})", origin_, ec.message()));
  const auto cwd = canonical_or_empty(".");
  const auto home = canonical_or_empty(std::getenv("HOME"));
  if (dest_ == dest_.root_path())
    throw InputError(fmt::format("{}: refusing to write into the root folder, expected a results folder", origin_));
  if (!cwd.empty() && is_ancestor_or_self(dest_, cwd))
    throw InputError(
        fmt::format("{}: is the current folder or one of its parents ({}); name a results folder "
                    "inside it, e.g. results/run1",
                    origin_, dest_.string()));
  if (!home.empty() && is_ancestor_or_self(dest_, home))
    throw InputError(fmt::format("{}: is the home folder or one of its parents ({}); name a results folder inside it",
                                 origin_, dest_.string()));
  const auto s = fs::status(dest_, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(fmt::format("{}: cannot inspect {} ({})", origin_, dest_.string(), ec.message()));
  if (!fs::exists(s)) return;
  if (!fs::is_directory(s)) throw InputError(fmt::format("{}: {} exists and is not a folder", origin_, dest_.string()));
  if (::access(dest_.c_str(), W_OK | X_OK) != 0)
    throw InputError(fmt::format("{}: cannot write into {} ({})", origin_, dest_.string(), errno_text(errno)));
  if (fs::exists(dest_ / kMarker)) {
    previous_ = read_marker(dest_ / kMarker, origin_);
    return;
  }
  for (fs::directory_iterator it(dest_, ec), end; !ec && it != end; it.increment(ec)) {
    const auto name = it->path().filename().string();
    if (is_staging(it->path())) continue;  // a run of ours, live or dead
    throw InputError(
        fmt::format("{}: {} is not empty and is not an armtraj results folder (no {} marker); "
                    "choose a new or empty folder",
                    origin_, dest_.string(), kMarker));
  }
  if (ec) throw InputError(fmt::format("{}: cannot read {} ({})", origin_, dest_.string(), ec.message()));
}

bool OutputFolder::is_staging(const fs::path& entry) {
  const pid_t pid = staging_pid(entry.filename().string());
  if (pid == 0) return false;
  std::error_code ec;
  if (fs::is_regular_file(entry / kStagingTag, ec)) return true;
  return ::kill(pid, 0) == 0 || errno != ESRCH;  // a live run that has not written its tag yet
}

OutputFolder::~OutputFolder() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  live_folders().erase(this);
  release_for_exit();
}

void OutputFolder::release_for_exit() noexcept {
  if (committed_) return;
  if (!staging_.empty()) remove_staging(staging_);
  std::error_code ec;
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);  // only if empty
}

const fs::path& OutputFolder::staging() {
  if (!staging_.empty()) return staging_;
  std::lock_guard<std::mutex> lock(registry_mutex());  // the signal cleanup sees every folder this run creates
  live_folders().insert(this);
  for (int attempt = 0;; ++attempt) {  // a concurrent run's cleanup may remove a new empty parent meanwhile
    make_destination();
    remove_stale_staging(dest_);
    std::random_device rd;
    const fs::path s = dest_ / fmt::format("{}{}-{:08x}", kStagingPrefix, ::getpid(), rd());
    if (::mkdir(s.c_str(), 0755) == 0) {
      staging_ = s;
      break;
    }
    if (errno != ENOENT || attempt == 3)
      throw OutputError(fmt::format("cannot create a staging folder in {}: {}", dest_.string(), errno_text(errno)));
  }
  write_bytes(staging_ / kStagingTag, "armtraj staging folder; removed when its run ends\n", false);
  return staging_;
}

void OutputFolder::make_destination() {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dest_; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0755) == 0)
      created_.push_back(*it);
    else if (errno != EEXIST)
      throw InputError(fmt::format("{}: cannot create folder {} ({})", origin_, it->string(), errno_text(errno)));
  }
  if (!fs::is_directory(dest_, ec)) throw InputError(fmt::format("{}: {} is not a folder", origin_, dest_.string()));
}

bool OutputFolder::listed(const std::string& name) {
  if (std::find(previous_.begin(), previous_.end(), name) != previous_.end()) return true;
  std::error_code ec;  // a concurrent run may have committed since: read its marker
  if (!fs::exists(dest_ / kMarker, ec)) return false;
  previous_ = read_marker(dest_ / kMarker, origin_);
  return std::find(previous_.begin(), previous_.end(), name) != previous_.end();
}

void OutputFolder::check_name(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
    throw std::logic_error(fmt::format("output file name '{}' is not a plain file name", name));
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(dest_ / name, ec));
  if (exists && !listed(name))
    throw InputError(fmt::format("{}: {} exists and was not written by armtraj; move it away or choose another folder",
                                 origin_, (dest_ / name).string()));
  if (std::find(files_.begin(), files_.end(), name) != files_.end())
    throw std::logic_error(fmt::format("output file {} staged twice", name));
}

void OutputFolder::write(const std::string& name, std::string_view bytes) {
  check_name(name);
  write_file_durable(staging() / name, bytes);
  files_.push_back(name);
}

bool OutputFolder::adopt(const std::string& name) {
  check_name(name);
  const fs::path p = staging() / name;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(p, ec))) return false;
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int e = errno;
    if (fd >= 0) ::close(fd);
    throw OutputError(fmt::format("cannot write {}: {}", p.string(), errno_text(e)));
  }
  ::close(fd);
  files_.push_back(name);
  return true;
}

void OutputFolder::discard(const std::string& name) {
  std::error_code ec;
  if (!staging_.empty()) fs::remove(staging_ / name, ec);
  files_.erase(std::remove(files_.begin(), files_.end(), name), files_.end());
}

void OutputFolder::write_marker(const std::vector<std::string>& files, const std::vector<std::string>& pending) {
  nlohmann::json j = {
      {"program", "armtraj"}, {"note", "files written by armtraj's last run into this folder"}, {"files", files}};
  if (!pending.empty()) j["pending"] = pending;  // a run is moving these in or out: each may be present or not
  const fs::path tmp = staging_ / (std::string(kMarker) + ".new");
  std::error_code ec;
  fs::remove(tmp, ec);
  write_bytes(tmp, j.dump(2) + "\n", false);  // under registry_mutex(): must not wait for the cleanup
  if (::rename(tmp.c_str(), (dest_ / kMarker).c_str()) != 0)
    throw OutputError(fmt::format("cannot write {}: {}", (dest_ / kMarker).string(), errno_text(errno)));
  fsync_dir(dest_);
}

namespace {
bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}
}  // namespace

void OutputFolder::commit() {
  (void)staging();
  const FolderLock folder_lock(dest_);  // one run at a time reads the marker and moves its files in
  std::error_code ec;
  previous_ = fs::exists(dest_ / kMarker, ec) ? read_marker(dest_ / kMarker, origin_) : std::vector<std::string>{};
  for (const auto& f : files_)  // a file that appeared meanwhile and is not armtraj's (previous_ is current here)
    if (fs::exists(fs::symlink_status(dest_ / f, ec)) && !contains(previous_, f))
      throw InputError(
          fmt::format("{}: {} exists and was not written by armtraj; move it away or choose another folder", origin_,
                      (dest_ / f).string()));
  std::lock_guard<std::mutex> lock(registry_mutex());  // the signal cleanup waits until the files are in place
  fsync_dir(staging_);
  move_in();
  remove_staging(staging_);
  fsync_dir(dest_);
  committed_ = true;
  live_folders().erase(this);
}

/// Whatever instant the run dies at (SIGKILL, power loss), the marker's `files` are present and every entry of
/// armtraj's is in its `files` or `pending`: files present before and after (replaced by an atomic rename) stay in
/// `files`; those that appear or go are `pending` while they move.
void OutputFolder::move_in() {
  std::error_code ec;
  std::vector<std::string> stable, pending, last;  // last: the marker's files once all have moved
  for (const auto& f : previous_) {
    const bool present = fs::is_regular_file(fs::symlink_status(dest_ / f, ec));
    if (present && (keep_others_ || contains(files_, f))) stable.push_back(f);
    if (keep_others_ && (present || contains(files_, f))) last.push_back(f);  // in the previous run's order
  }
  for (const auto& f : files_)
    if (!contains(last, f)) last.push_back(f);
  for (const auto& f : previous_)
    if (!contains(stable, f)) pending.push_back(f);
  for (const auto& f : files_)
    if (!contains(stable, f) && !contains(pending, f)) pending.push_back(f);
  if (!pending.empty()) write_marker(stable, pending);
  for (const auto& f : files_)
    if (::rename((staging_ / f).c_str(), (dest_ / f).c_str()) != 0)
      throw OutputError(fmt::format("cannot move {} into place: {}", (dest_ / f).string(), errno_text(errno)));
  if (!keep_others_)
    for (const auto& f : previous_)
      if (!contains(files_, f) && fs::is_regular_file(fs::symlink_status(dest_ / f, ec))) fs::remove(dest_ / f, ec);
  write_marker(last, {});
}

void install_signal_cleanup() {
  std::signal(SIGXFSZ, SIG_IGN);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    while (sigwait(&set, &sig) != 0) {
    }
    cancelled() = true;  // writers stop at their next file
    std::thread([sig] {  // the exit is certain: a cleanup stuck in the file system does not keep the program alive
      std::this_thread::sleep_for(std::chrono::seconds(kCleanupSeconds));
      ::_exit(128 + sig);
    })
        .detach();
    std::lock_guard<std::mutex> lock(registry_mutex());
    for (int pid : running_children()) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);  // gone before its folder is removed (ECHILD if already reaped)
    }
    for (auto* f : live_folders()) f->release_for_exit();
    ::_exit(128 + sig);
  }).detach();
}

}  // namespace armtraj::io

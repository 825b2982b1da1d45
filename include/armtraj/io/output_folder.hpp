#pragma once
/// @file output_folder.hpp
/// The one way armtraj writes results: into a folder it owns. A folder is armtraj's when it holds the
/// marker file `.armtraj-results` (JSON: the files of the last run); a new or empty folder becomes one.
/// Rules (never delete or overwrite what armtraj did not write):
///  - a non-empty folder without the marker is refused (InputError), as are `/`, the current folder and
///    its ancestors, the home folder and its ancestors, dangling or looping symbolic links;
///  - files are staged in a hidden folder inside the destination, each written, flushed and fsynced;
///    a failed write (disk full, EIO) throws OutputError and leaves the previous results untouched;
///  - commit() renames each staged file over its previous version (atomic per file) and removes only
///    the files that the previous run listed and this run did not write; unknown files are left alone;
///  - staging folders of runs that died (their process is gone) are removed; SIGINT/SIGTERM/SIGHUP
///    remove the staging folder of a live run and the folders it created (install_signal_cleanup());
///  - concurrent runs (processes) into one folder commit one after the other under an flock(2) on the
///    folder: each re-reads the marker, so the folder holds the last run's files and its marker lists them;
///  - a run that dies while moving its files in leaves the marker's `files` present and its other files listed as
///    `pending` (present or not), which the next run replaces or removes.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace armtraj::io {

class OutputFolder {
 public:
  /// `dest`: the folder as given; `origin`: how the user named it in messages, e.g. "--out res".
  /// Validates the destination (InputError) but creates nothing until the first write.
  OutputFolder(const std::string& dest, std::string origin);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The destination, absolute and normalised.
  [[nodiscard]] const std::filesystem::path& path() const { return dest_; }
  /// The staging folder (created on first use): child programs may write files here, then adopt().
  const std::filesystem::path& staging();
  /// Stages file `name` (a plain file name) with `bytes`. Throws OutputError when the write fails and
  /// InputError when `name` exists in the destination but was not written by armtraj.
  void write(const std::string& name, std::string_view bytes);
  /// Takes a file that a child program created in staging() into the run (fsynced); false if absent.
  bool adopt(const std::string& name);
  /// Drops a staged file (e.g. a helper script) from the run.
  void discard(const std::string& name);
  /// The files of this run, in the order staged.
  [[nodiscard]] const std::vector<std::string>& files() const { return files_; }
  /// Moves the staged files into place and records them in the marker.
  void commit();
  /// Makes commit() add this run's files to the previous run's instead of replacing them (`armtraj view` writes the
  /// page into a results folder and keeps the rest).
  void keep_others() { keep_others_ = true; }
  /// For the signal cleanup (registry lock held): removes the staging folder and the new folders of a run
  /// that has not committed.
  void release_for_exit() noexcept;

 private:
  void resolve(const std::string& dest);
  void make_destination();
  static bool is_staging(const std::filesystem::path& entry);
  /// Whether the marker lists `name` (re-read when a concurrent run may have committed since).
  bool listed(const std::string& name);
  void check_name(const std::string& name);
  /// Replaces the marker (atomically): `files` present, `pending` being moved in or out.
  void write_marker(const std::vector<std::string>& files, const std::vector<std::string>& pending);
  void move_in();
  std::filesystem::path dest_, staging_;
  std::string origin_;
  std::vector<std::string> previous_, files_;
  std::vector<std::filesystem::path> created_;  ///< folders this run created (removed again if left empty)
  bool committed_ = false;
  bool keep_others_ = false;
};

/// Writes `bytes` to a new file `path` (must not exist), flushed and fsynced; OutputError on failure.
void write_file_durable(const std::filesystem::path& path, std::string_view bytes);

/// For programs: blocks SIGINT, SIGTERM and SIGHUP in the calling thread (call before any thread is
/// started) and handles them on a dedicated thread that removes every live staging folder, stops child
/// programs and exits with 128 + signal. Also ignores SIGXFSZ so that an over-size write is an error.
void install_signal_cleanup();

}  // namespace armtraj::io

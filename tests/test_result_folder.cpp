// Whole result folders (issue 11): whatever moment a run is killed at, its folder never shows an
// older run's results beside newer ones, and summary.json stands only beside its own run's
// files; an interrupt writes what the run has, marked incomplete; a full disk stops the run at
// once and leaves no half of a result. The program itself is run (fork + exec) and killed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/output_error.hpp"
#include "io/run_output.hpp"

namespace dropgrid {
namespace {

namespace fs = std::filesystem;

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::current_path() / "result_folder_work" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

// Starts the program with `args`, its output into `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    std::vector<char*> argv;
    std::string program = DROPGRID_BINARY;
    argv.push_back(program.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Exit status, or 128 + signal.
int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int run_program(const std::vector<std::string>& args, const fs::path& log) { return wait_for(spawn(args, log)); }

// A grid drop of about a second: 20 x 20 nodes, 0.05 s, 500 history rows.
fs::path grid_model(const fs::path& dir, const std::string& interval = "1e-4") {
  const fs::path model = dir / "grid.yaml";
  const int rc = run_program({"generate", "grid", "--nx", "20", "--ny", "20", "--t-end", "0.05", "--output-interval", interval,
                              "--name", "new run", "-o", model.string()},
                             dir / "generate.log");
  EXPECT_EQ(rc, 0) << slurp(dir / "generate.log");
  return model;
}

// An older run's results, each file marked so that any of it left is recognised.
void plant_older_run(const fs::path& out) {
  fs::create_directories(out / "vtk");
  std::ofstream(out / "history.csv") << "t,older\n0,1\n";
  std::ofstream(out / "energy.csv") << "t,older\n0,1\n";
  std::ofstream(out / "events.csv") << "t,node,from,to\n0,999999,older,older\n";
  std::ofstream(out / "vtk" / "drop.pvd") << "older\n";
  std::ofstream(out / "summary.json") << "{\"name\": \"older run\", \"complete\": true}\n";
}

bool any_older(const fs::path& out) {
  return (fs::exists(out / "history.csv") && first_line(out / "history.csv") == "t,older") ||
         (fs::exists(out / "energy.csv") && first_line(out / "energy.csv") == "t,older") ||
         (fs::exists(out / "events.csv") && slurp(out / "events.csv").find("older") != std::string::npos) ||
         (fs::exists(out / "vtk" / "drop.pvd") && slurp(out / "vtk" / "drop.pvd") == "older\n") ||
         (fs::exists(out / "summary.json") && slurp(out / "summary.json").find("older run") != std::string::npos);
}

bool all_older(const fs::path& out) {
  return fs::exists(out / "history.csv") && first_line(out / "history.csv") == "t,older" &&
         fs::exists(out / "energy.csv") && first_line(out / "energy.csv") == "t,older" && fs::exists(out / "events.csv") &&
         slurp(out / "events.csv").find("older") != std::string::npos &&
         slurp(out / "summary.json").find("older run") != std::string::npos;
}

// The folder holds one run's results: all of the older run's, or none of them; and a new
// summary.json only beside the new run's history and events.
void expect_one_run(const fs::path& out, const std::string& when) {
  if (all_older(out)) return;  // killed before the run began to write
  EXPECT_FALSE(any_older(out)) << when << ": an older run's file beside newer ones";
  if (fs::exists(out / "summary.json")) {
    EXPECT_NE(slurp(out / "summary.json").find("\"name\": \"new run\""), std::string::npos) << when;
    EXPECT_TRUE(fs::exists(out / "history.csv")) << when << ": a summary without its history";
    EXPECT_TRUE(fs::exists(out / "events.csv")) << when << ": a summary without its events";
    EXPECT_TRUE(fs::exists(out / "energy.csv")) << when << ": a summary without its energy history";
  }
  for (const fs::directory_entry& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    const bool known = name == "history.csv" || name == "energy.csv" || name == "deformed.csv" || name == "events.csv" ||
                       name == "summary.json" || name == "vtk" ||
                       name.rfind(".dropgrid-run-", 0) == 0;
    EXPECT_TRUE(known) << when << ": unexpected " << name;
  }
}

TEST(RunOutput, ClearsTheOlderResultsKeepsOtherFilesAndCommitsAsOneSet) {
  const fs::path out = work_dir("unit");
  plant_older_run(out);
  std::ofstream(out / "notes.txt") << "the user's own file\n";
  // A staging folder of a run that is gone (a child that has exited) and one of a live process.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  wait_for(dead);
  fs::create_directories(out / (".dropgrid-run-" + std::to_string(dead)));
  fs::create_directories(out / (".dropgrid-run-" + std::to_string(getppid())));
  {
    RunOutput o(out.string());
    EXPECT_FALSE(any_older(out));
    EXPECT_TRUE(fs::exists(out / "notes.txt"));
    EXPECT_FALSE(fs::exists(out / (".dropgrid-run-" + std::to_string(dead))));
    EXPECT_TRUE(fs::exists(out / (".dropgrid-run-" + std::to_string(getppid()))));
    EXPECT_TRUE(fs::is_directory(o.staging()));
    std::ofstream(fs::path(o.staging()) / "history.csv") << "t\n0\n";
    std::ofstream(fs::path(o.staging()) / "summary.json") << "{}\n";
  }  // not committed: the staging folder goes, nothing is moved
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / (".dropgrid-run-" + std::to_string(getpid()))));
  {
    RunOutput o(out.string());
    std::ofstream(fs::path(o.staging()) / "history.csv") << "t\n0\n";
    std::ofstream(fs::path(o.staging()) / "events.csv") << "t,node,from,to\n";
    std::ofstream(fs::path(o.staging()) / "summary.json") << "{}\n";
    o.commit();
    EXPECT_FALSE(fs::exists(o.staging()));
  }
  EXPECT_TRUE(fs::exists(out / "history.csv") && fs::exists(out / "events.csv") && fs::exists(out / "summary.json"));
  EXPECT_THROW(RunOutput((out / "notes.txt" / "sub").string()), OutputError);  // a file in the way
}

TEST(ResultFolder, KilledAtRandomMomentsNeverLeavesAMixedFolder) {
  const fs::path dir = work_dir("kill");
  const fs::path model = grid_model(dir);
  // The run's length on this machine now, to spread the kills over it.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run_program({"run", model.string(), "--out", (dir / "reference").string(), "-q"}, dir / "reference.log"), 0)
      << slurp(dir / "reference.log");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::mt19937 random(20261215);
  std::uniform_real_distribution<double> moment(0.0, 1.1 * seconds);
  for (int trial = 0; trial < 8; ++trial) {
    const fs::path out = dir / ("trial_" + std::to_string(trial));
    plant_older_run(out);
    const double at = moment(random);
    const pid_t pid = spawn({"run", model.string(), "--out", out.string(), "-q"}, dir / "trial.log");
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, SIGKILL);
    wait_for(pid);
    expect_one_run(out, "killed at " + std::to_string(at) + " s of " + std::to_string(seconds));
    // The next run into the folder completes and clears the killed one's staging folder.
    ASSERT_EQ(run_program({"run", model.string(), "--out", out.string(), "-q"}, dir / "again.log"), 0) << slurp(dir / "again.log");
    for (const fs::directory_entry& e : fs::directory_iterator(out))
      EXPECT_NE(e.path().filename().string().rfind(".dropgrid-run-", 0), 0u) << "left behind: " << e.path();
    EXPECT_EQ(slurp(out / "history.csv"), slurp(dir / "reference" / "history.csv"));
  }
}

TEST(ResultFolder, AnInterruptWritesWhatTheRunHasMarkedIncomplete) {
  const fs::path dir = work_dir("interrupt");
  const fs::path model = grid_model(dir);
  const fs::path out = dir / "out";
  plant_older_run(out);
  const pid_t pid = spawn({"run", model.string(), "--out", out.string()}, dir / "run.log");
  // Wait until it integrates (its staging folder exists), then a little more.
  for (int i = 0; i < 400 && !fs::exists(out / (".dropgrid-run-" + std::to_string(pid))); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  const int rc = wait_for(pid);
  const std::string log = slurp(dir / "run.log");
  if (rc == 0) GTEST_SKIP() << "the run ended before the interrupt reached it";
  EXPECT_EQ(rc, 130) << log;
  EXPECT_NE(log.find("interrupted at t = "), std::string::npos) << log;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"complete\": false"), std::string::npos) << summary.substr(0, 400);
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "history.csv"));
  EXPECT_FALSE(any_older(out));
}

// A small tmpfs stands for a full disk (root only; skipped with a message elsewhere).
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = work_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    disk_ = dir_ / "disk";
    fs::create_directories(disk_);
    if (mount("tmpfs", disk_.c_str(), "tmpfs", 0, "size=2m") != 0)
      GTEST_SKIP() << "cannot mount a 2 MB tmpfs here (" << std::strerror(errno) << "): the full-disk test needs root";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) umount(disk_.c_str());
  }
  fs::path dir_, disk_;
  bool mounted_ = false;
};

TEST_F(FullDisk, AHistoryLargerThanTheDiskIsRefusedBeforeTheRun) {
  const fs::path model = grid_model(dir_, "1e-5");  // about 3 MB of history
  const fs::path out = disk_ / "out";
  const int rc = run_program({"run", model.string(), "--out", out.string(), "-q"}, dir_ / "run.log");
  const std::string log = slurp(dir_ / "run.log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("history.csv and energy.csv needs about"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_TRUE(fs::is_empty(out)) << "results or a staging folder were left";
}

TEST_F(FullDisk, AFullDiskDuringTheRunStopsItAtOnceWithNoHalfResult) {
  const fs::path model = grid_model(dir_);  // 0.3 MB of history; the ParaView series is 28 MB
  const fs::path out = disk_ / "out";
  const auto start = std::chrono::steady_clock::now();
  const int rc = run_program({"run", model.string(), "--out", out.string(), "-q", "--vtk"}, dir_ / "run.log");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string log = slurp(dir_ / "run.log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("cannot write"), std::string::npos) << log;
  // It names the file as the results would have it, in the folder asked for, not its staged copy.
  EXPECT_NE(log.find(out.string() + "/"), std::string::npos) << log;
  EXPECT_EQ(log.find(".dropgrid-run-"), std::string::npos) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_TRUE(fs::is_empty(out)) << "results or a staging folder were left";
  std::printf("the full disk stopped the run after %.2f s\n", seconds);
}

}  // namespace
}  // namespace dropgrid

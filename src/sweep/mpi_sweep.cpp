// The MPI driver (built with STARLING_MPI). Protocol, all on MPI_COMM_WORLD:
//   worker -> 0  kRequest  (empty)          one per free worker thread
//   worker -> 0  kResult   JSON {index,row} a finished run; also asks for the next
//   0 -> worker  kAssign   uint64 index     run this (index into the run list)
//   0 -> worker  kStop     (empty)          no more work for that thread slot
//   worker -> 0  kDone     (empty)          every slot stopped and idle
//   worker -> 0  kAlive    (empty)          heartbeat, every kHeartbeat
// Only each process's main thread calls MPI (MPI_THREAD_FUNNELED).
//
// A worker not heard from for SweepOptions::mpi_timeout is taken for dead:
// its runs in flight become `lost` rows and it is sent nothing more. This only
// matters when the launcher keeps the job alive after a rank died (OpenMPI:
// `mpirun --enable-recovery`); by default mpirun ends the whole job instead.

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "starling/common/errors.hpp"
#include "starling/common/work_pool.hpp"
#include "starling/sweep/executor.hpp"
#include "starling/sweep/mpi_sweep.hpp"

namespace starling::sweep {

namespace {

enum Tag : int { kRequest = 1, kResult = 2, kAssign = 3, kStop = 4, kDone = 5, kAlive = 6 };

using Clock = std::chrono::steady_clock;
constexpr auto kHeartbeat = std::chrono::seconds(2);

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(len)));
}

void send_empty(int dest, int tag) { check(MPI_Send(nullptr, 0, MPI_BYTE, dest, tag, MPI_COMM_WORLD), "MPI_Send"); }

void send_text(int dest, int tag, const std::string& text) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD), "MPI_Send");
}

/// Receives the message `status` describes (after a probe) as bytes.
std::string receive(const MPI_Status& probed) {
  int count = 0;
  check(MPI_Get_count(&probed, MPI_BYTE, &count), "MPI_Get_count");
  std::string data(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(data.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv");
  return data;
}

/// Rank 0: hands out runs in execution order and records the rows.
void coordinate(SweepSession& session, int size) {
  const std::vector<const RunSpec*> todo = session.todo();
  std::size_t next = 0;
  const auto* stop = session.options().stop;
  const auto timeout = std::chrono::duration<double>(session.options().mpi_timeout_seconds);
  struct Worker {
    bool active = true;
    Clock::time_point heard;
    std::set<std::size_t> in_flight;  // run indices
  };
  std::vector<Worker> workers(static_cast<std::size_t>(size));
  workers[0].active = false;
  for (auto& w : workers) w.heard = Clock::now();
  auto active = [&] {
    return std::any_of(workers.begin(), workers.end(), [](const Worker& w) { return w.active; });
  };
  while (active()) {
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
    if (!flag) {
      // Nothing to do: look for silent workers, then wait a little.
      for (std::size_t r = 1; r < workers.size(); ++r) {
        Worker& w = workers[r];
        if (!w.active || Clock::now() - w.heard < timeout) continue;
        std::fprintf(stderr, "\nrank %zu not heard from for %.0f s: taken for dead; its %zu runs in flight are lost\n",
                     r, timeout.count(), w.in_flight.size());
        for (std::size_t index : w.in_flight) {
          RunRow row;
          row.status = RowStatus::lost;
          row.message = "MPI rank " + std::to_string(r) + " went away during the run";
          row.worker = "rank " + std::to_string(r);
          session.record(session.list().runs.at(index), std::move(row));
        }
        w.in_flight.clear();
        w.active = false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const std::string data = receive(st);
    Worker& w = workers.at(static_cast<std::size_t>(st.MPI_SOURCE));
    w.heard = Clock::now();
    if (!w.active) continue;  // a worker declared dead that was only slow: ignore it
    if (st.MPI_TAG == kAlive) continue;
    if (st.MPI_TAG == kDone) {
      w.active = false;
      continue;
    }
    if (st.MPI_TAG == kResult) {
      const auto j = nlohmann::ordered_json::parse(data);
      const std::size_t index = j.at("index").get<std::size_t>();
      w.in_flight.erase(index);
      session.record(session.list().runs.at(index), row_from_json(j.at("row")));
    }
    // Every request and every result asks for the next run.
    if (next < todo.size() && !(stop && stop->load())) {
      const std::uint64_t index = todo[next++]->index;
      w.in_flight.insert(static_cast<std::size_t>(index));
      check(MPI_Send(&index, 1, MPI_UINT64_T, st.MPI_SOURCE, kAssign, MPI_COMM_WORLD), "MPI_Send");
    } else {
      send_empty(st.MPI_SOURCE, kStop);
    }
  }
}

/// A rank's runs between its MPI thread and its run threads: indices rank 0
/// assigned and rows finished, both waiting to be taken.
class RankQueue {
 public:
  void assign(std::size_t index) {
    {
      const std::lock_guard<std::mutex> guard(lock_);
      tasks_.push_back(index);
    }
    wake_.notify_one();
  }
  /// Blocks until a run is assigned; empty once closed with nothing left.
  std::optional<std::size_t> next_task() {
    std::unique_lock<std::mutex> guard(lock_);
    wake_.wait(guard, [&] { return closing_ || !tasks_.empty(); });
    if (tasks_.empty()) return std::nullopt;
    const std::size_t index = tasks_.front();
    tasks_.pop_front();
    return index;
  }
  void finished(std::size_t index, RunRow row) {
    const std::lock_guard<std::mutex> guard(lock_);
    results_.emplace_back(index, std::move(row));
  }
  std::deque<std::pair<std::size_t, RunRow>> take_results() {
    std::deque<std::pair<std::size_t, RunRow>> ready;
    const std::lock_guard<std::mutex> guard(lock_);
    ready.swap(results_);
    return ready;
  }
  void close() {
    {
      const std::lock_guard<std::mutex> guard(lock_);
      closing_ = true;
    }
    wake_.notify_all();
  }

 private:
  std::mutex lock_;
  std::condition_variable wake_;
  std::deque<std::size_t> tasks_;
  std::deque<std::pair<std::size_t, RunRow>> results_;
  bool closing_ = false;
};

/// Ranks > 0: `jobs` threads run what rank 0 assigns; this (the only MPI)
/// thread passes assignments in and results out.
void work(const SweepSession& session, int rank, int jobs) {
  RankQueue queue;
  const auto& options = session.options();
  WorkerThreads threads(jobs, [&] {
    while (const std::optional<std::size_t> index = queue.next_task()) {
      const RunSpec& run = session.list().runs.at(*index);
      RunOneOptions one;
      if (options.keep_runs) one.keep_dir = session.store().run_dir(run);
      one.stop = options.stop;
      RunRow row = run_one(session.spec(), run, one);
      row.worker = "rank " + std::to_string(rank);
      queue.finished(*index, std::move(row));
    }
  });

  for (int i = 0; i < jobs; ++i) send_empty(0, kRequest);
  int stops = 0, in_flight = 0;
  auto last_sent = Clock::now();
  while (stops < jobs || in_flight > 0) {
    bool busy = false;
    if (Clock::now() - last_sent >= kHeartbeat) {
      send_empty(0, kAlive);
      last_sent = Clock::now();
    }
    for (auto& [index, row] : queue.take_results()) {
      const nlohmann::ordered_json j = {{"index", index}, {"row", row_to_json(row)}};
      send_text(0, kResult, j.dump());
      last_sent = Clock::now();
      --in_flight;
      busy = true;
    }
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
    if (flag) {
      busy = true;
      if (st.MPI_TAG == kAssign) {
        std::uint64_t index = 0;
        check(MPI_Recv(&index, 1, MPI_UINT64_T, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        queue.assign(static_cast<std::size_t>(index));
        ++in_flight;
      } else {
        receive(st);
        ++stops;
      }
    }
    // Runs take seconds: polling every few milliseconds costs nothing.
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  queue.close();
  threads.join();
  send_empty(0, kDone);
}

}  // namespace

bool mpi_available() { return true; }

bool mpi_launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

MpiSweepResult run_sweep_mpi(const SweepOptions& options) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // Errors come back as codes (thrown as exceptions) instead of aborting at once,
  // so rank 0 can still report; see docs/SWEEPS.md for what a dead rank does.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MpiSweepResult result;
  result.writer = rank == 0;

  if (size == 1) {
    // A single rank is an ordinary threaded sweep.
    MPI_Finalize();
    result.outcome = run_sweep(options);
    return result;
  }

  // Every rank validates the same file; rank 0 alone reports a problem.
  std::optional<SweepSession> session;
  std::string error;
  try {
    SweepOptions mine = options;
    if (rank != 0) mine.quiet = true;
    session.emplace(mine);
    if (rank == 0) session->open_output();
  } catch (const InputError& e) {
    error = e.what();
  }
  // The workers start only if rank 0 (which also opened DIR) succeeded.
  int ok = error.empty() ? 1 : 0, all_ok = 0;
  MPI_Allreduce(&ok, &all_ok, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!all_ok) {
    MPI_Finalize();
    if (rank == 0) throw InputError(error.empty() ? "another MPI rank could not read the sweep (see its messages)" : error);
    if (!error.empty()) std::cerr << "rank " << rank << ": error: " << error << "\n";
    result.exit_code = 2;
    return result;
  }

  if (rank == 0) {
    coordinate(*session, size);
    MPI_Finalize();
    result.outcome = session->finish();  // after MPI: plots fork gnuplot
  } else {
    work(*session, rank, options.jobs > 0 ? options.jobs : 1);
    MPI_Finalize();
    result.exit_code = options.stop && options.stop->load() ? 130 : 0;
  }
  return result;
}

}  // namespace starling::sweep

#include "mpi/frame_farm.hpp"

#include <chrono>
#include <cstring>
#include <filesystem>
#include <limits>
#include <new>

#include "brink/error.hpp"
#include "mpi/collective.hpp"
#include "mpi/frame_counter.hpp"

namespace brink::mpi {
namespace {

constexpr int kSummaryTag = 1;  // a frame's report, to rank 0
constexpr int kDoneTag = 2;     // a rank takes no more frames

void send_line(MPI_Comm comm, const std::string& line, int tag) {
  MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, tag, comm);
}

// Receives one message from any rank; returns its tag (0 when none is waiting and !wait).
int receive_line(MPI_Comm comm, std::string& line, bool wait) {
  MPI_Status status;
  int ready = 1;
  if (wait)
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, comm, &status);
  else
    MPI_Iprobe(MPI_ANY_SOURCE, kSummaryTag, comm, &ready, &status);
  if (!ready) return 0;
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  line.resize(static_cast<std::size_t>(length));
  MPI_Recv(line.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, comm, MPI_STATUS_IGNORE);
  return status.MPI_TAG;
}

// A report's fixed head, then its text.
struct Head {
  std::uint64_t frame = 0;
  std::uint8_t failed = 0;
  std::uint8_t has_time = 0;
  double time = 0.0;
  std::uint64_t particles = 0, boundary = 0;
  double seconds = 0.0;
};

std::string encode(std::size_t f, const FarmReport& r) {
  const Head head{f, r.failed, r.time.has_value(), r.time.value_or(0.0), r.particles, r.boundary, r.seconds};
  std::string message(sizeof head, '\0');
  std::memcpy(message.data(), &head, sizeof head);
  return message + r.text;
}

std::size_t decode(const std::string& message, FarmReport& r) {
  Head head;
  std::memcpy(&head, message.data(), sizeof head);
  r.failed = head.failed;
  r.text = message.substr(sizeof head);
  r.particles = head.particles, r.boundary = head.boundary, r.seconds = head.seconds;
  r.time = head.has_time ? std::optional<double>(head.time) : std::nullopt;
  return head.frame;
}

}  // namespace

void farm(MPI_Comm comm, std::size_t frames, bool keep_going, const FarmCalls& calls) {
  const int me = rank_of(comm), size = size_of(comm);
  const std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t failed = none;  // the frame this rank failed on (and stopped at)
  int kind = 0;                 // 1 bad input, 2 internal
  std::string message;
  const auto handle = [&](const std::string& line) {
    FarmReport r;
    const std::size_t f = decode(line, r);
    calls.record(f, r);
  };
  {
    FrameCounter counter(comm, frames);
    while (const auto f = counter.next()) {
      if (me == 0) {
        std::string line;
        while (receive_line(comm, line, false) == kSummaryTag) handle(line);
        if (calls.before) calls.before(*f);
      }
      const auto start = std::chrono::steady_clock::now();
      FarmReport report;
      int frame_kind = 0;
      try {
        report = calls.work(*f);
      } catch (const InputError& e) {
        frame_kind = 1, report.text = e.what();
      } catch (const std::filesystem::filesystem_error& e) {
        frame_kind = 1, report.text = e.what();
      } catch (const std::bad_alloc&) {
        frame_kind = 1, report.text = calls.out_of_memory(*f);
      } catch (const std::exception& e) {
        frame_kind = 2, report.text = e.what();
      }
      report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (frame_kind == 2 || (frame_kind == 1 && !keep_going)) {
        failed = *f, kind = frame_kind, message = report.text;
        counter.stop();
        break;
      }
      report.failed = frame_kind != 0;
      if (me == 0)
        calls.record(*f, report);
      else
        send_line(comm, encode(*f, report), kSummaryTag);
    }
    if (me != 0) {
      send_line(comm, "", kDoneTag);
    } else {
      for (int finished = 1; finished < size;) {
        std::string line;
        if (receive_line(comm, line, true) == kDoneTag)
          ++finished;
        else
          handle(line);
      }
    }
  }  // the counter's window is freed here, on every rank
  // The lowest failing frame's error, on every rank.
  std::uint64_t first = failed;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_UINT64_T, MPI_MIN, comm);
  if (first == none) return;
  int speaker = failed == first ? me : size;
  MPI_Allreduce(MPI_IN_PLACE, &speaker, 1, MPI_INT, MPI_MIN, comm);
  MPI_Bcast(&kind, 1, MPI_INT, speaker, comm);
  message = broadcast(comm, message, speaker);
  if (kind == 1) throw InputError(message);
  throw InternalError(message);
}

}  // namespace brink::mpi

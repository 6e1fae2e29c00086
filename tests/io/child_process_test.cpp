// run_in_child(): what the child sends arrives whole, its errors come back as they were thrown, and a
// child that crashes is an InputError naming the file and the library.
#include "io/core/child_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <cstdint>
#include <new>
#include <numeric>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "io/core/particle_pipe.hpp"
#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

const std::filesystem::path kPath = "frame.h5";

std::string message_of(const std::function<void(ChildOutput&)>& work) {
  try {
    run_in_child(kPath, "libtest", work, [](ChildInput& in) {
      std::uint8_t byte;
      in.read(&byte, 1);
    });
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// Much more than one write or read moves at once.
TEST(ChildProcess, ALargeResultArrivesWhole) {
  std::vector<std::uint32_t> sent(3'000'000);
  std::iota(sent.begin(), sent.end(), 7u);
  std::vector<std::uint32_t> received(sent.size());
  run_in_child(
      kPath, "libtest", [&](ChildOutput& out) { out.write(sent.data(), sent.size() * sizeof sent[0]); },
      [&](ChildInput& in) { in.read(received.data(), received.size() * sizeof received[0]); });
  EXPECT_EQ(received, sent);
}

TEST(ChildProcess, ErrorsComeBackAsThrown) {
  EXPECT_EQ(message_of([](ChildOutput&) { throw InputError("frame.h5: /particles: no such group"); }),
            "frame.h5: /particles: no such group");
  try {
    run_in_child(
        kPath, "libtest", [](ChildOutput&) { throw InternalError("stage: broke"); }, [](ChildInput&) {});
    ADD_FAILURE() << "no error";
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "stage: broke");
  }
  EXPECT_THROW(run_in_child(
                   kPath, "libtest", [](ChildOutput&) { throw std::bad_alloc(); }, [](ChildInput&) {}),
               std::bad_alloc);
}

TEST(ChildProcess, ACrashIsAnInputErrorNamingTheFileAndTheLibrary) {
  for (const int signal : {SIGSEGV, SIGFPE, SIGABRT}) {
    SCOPED_TRACE(signal);
    const std::string message = message_of([&](ChildOutput&) { ::raise(signal); });
    EXPECT_EQ(message.rfind("frame.h5: libtest crashed reading it (", 0), 0u) << message;
    EXPECT_NE(message.find("): a damaged file"), std::string::npos) << message;
  }
  // A crash after part of the result was sent.
  const std::string message = message_of([](ChildOutput& out) {
    const std::uint8_t byte = 1;
    out.write(&byte, 1);
    ::raise(SIGSEGV);
  });
  EXPECT_EQ(message.rfind("frame.h5: libtest crashed reading it (", 0), 0u) << message;
}

TEST(ChildProcess, ParticlesCrossByteForByte) {
  ParticleData sent;
  sent.dim = 2;
  sent.coordinates = {0.5, -1, 2.25, 1e300, -0.0, 3};
  sent.time = 0.125;
  auto store = std::make_shared<AttributeStore>();
  Attribute& rho = store->items.emplace_back();
  rho.name = "rho";
  rho.type = AttributeType::float32;
  rho.bytes.resize(3 * 4, std::byte{0x41});
  Attribute& id = store->items.emplace_back();
  id.name = "id";
  id.type = AttributeType::uint16;
  id.components = 2;
  id.role = AttributeRole::field;
  id.bytes.resize(3 * 2 * 2, std::byte{0x07});
  sent.attributes = store;
  ParticleData received;
  run_in_child(
      kPath, "libtest", [&](ChildOutput& out) { send_particles(out, sent); },
      [&](ChildInput& in) { received = receive_particles(in); });
  EXPECT_EQ(received.dim, 2);
  EXPECT_EQ(received.coordinates, sent.coordinates);
  EXPECT_EQ(received.time, sent.time);
  ASSERT_TRUE(received.attributes);
  ASSERT_EQ(received.attributes->items.size(), 2u);
  for (std::size_t a = 0; a < 2; ++a) {
    const Attribute &want = sent.attributes->items[a], &got = received.attributes->items[a];
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.type, want.type);
    EXPECT_EQ(got.components, want.components);
    EXPECT_EQ(got.role, want.role);
    EXPECT_EQ(got.bytes, want.bytes);
  }
  ParticleData bare;
  bare.coordinates = {1, 2, 3};
  run_in_child(
      kPath, "libtest", [&](ChildOutput& out) { send_particles(out, bare); },
      [&](ChildInput& in) { received = receive_particles(in); });
  EXPECT_EQ(received.coordinates, bare.coordinates);
  EXPECT_FALSE(received.attributes);
  EXPECT_FALSE(received.time);
}

}  // namespace
}  // namespace brink::io::test

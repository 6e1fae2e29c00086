// Read and write throughput of VTK XML (.vtu, appended raw and zlib) against legacy binary VTK, on
// 1M particles with a PySPH-like set of arrays; and expat (the parser brink uses) against pugixml on
// the XML of a file, to show what the choice costs. Usage:
//   vtk_xml_throughput [scratch directory] [more .vtu/.vtp files to read, e.g. VTK-written ones]
// Each figure is the best of 3 runs; writes include the fsync and rename of io::AtomicFile. MB/s count
// the file's bytes. Run with OMP_WAIT_POLICY=passive (zlib blocks are (de)compressed in parallel).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <pugixml.hpp>
#include <random>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "io/core/file_bytes.hpp"
#include "io/core/xml_events.hpp"

namespace {

constexpr std::size_t particle_count = 1000000;

double best_of_3(const std::function<void()>& work) {
  double best = 1e300;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    work();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

// A jittered lattice with a smooth velocity field, a density near 1000 and ids: compresses as
// simulation output does (partly), unlike white noise.
brink::io::ParticleData particles() {
  std::mt19937_64 random(3);
  std::normal_distribution<double> jitter(0.0, 0.01);
  brink::io::ParticleData data;
  data.dim = 3;
  const std::size_t side = 100;
  std::vector<float> velocity;
  std::vector<double> density;
  std::vector<std::int64_t> id;
  for (std::size_t i = 0; i < particle_count; ++i) {
    const double p[3] = {static_cast<double>(i % side) * 0.01 + jitter(random),
                         static_cast<double>(i / side % side) * 0.01 + jitter(random),
                         static_cast<double>(i / side / side) * 0.01 + jitter(random)};
    data.coordinates.insert(data.coordinates.end(), p, p + 3);
    velocity.insert(velocity.end(),
                    {static_cast<float>(std::sin(p[1])), static_cast<float>(std::cos(p[0])), 0.0f});
    density.push_back(1000.0 + 10.0 * p[2] + jitter(random));
    id.push_back(static_cast<std::int64_t>(i));
  }
  auto bytes = [](const auto& v) {
    return std::span<const std::byte>(reinterpret_cast<const std::byte*>(v.data()), v.size() * sizeof(v[0]));
  };
  const brink::io::AttributeValues attributes[] = {
      {{"velocity", brink::io::AttributeType::float32, 3}, bytes(velocity)},
      {{"rho", brink::io::AttributeType::float64, 1}, bytes(density)},
      {{"id", brink::io::AttributeType::int64, 1}, bytes(id)},
  };
  brink::io::set_attributes(data, attributes);
  data.time = 1.25;
  return data;
}

double megabytes(const std::filesystem::path& path) {
  return static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir =
      argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::temp_directory_path();
  const brink::io::ParticleData data = particles();
  const std::vector<std::uint8_t> flags(particle_count, 1);
  const brink::io::LabelColumn labels[] = {{"boundary", flags}};

  fmt::print("{} particles: xyz float64, velocity 3 x float32, rho float64, id int64, boundary uint8\n",
             particle_count);
  fmt::print("{:<26} {:>8} {:>10} {:>10} {:>10} {:>10}\n", "format", "MB", "write s", "write MB/s", "read s",
             "read MB/s");
  struct Case {
    const char* name;
    const char* file;
    bool compress;
  };
  for (const Case& c :
       {Case{"legacy VTK binary", "bench.vtk", false}, Case{"vtu appended raw", "bench.vtu", false},
        Case{"vtu appended zlib", "bench_zlib.vtu", true}}) {
    const std::filesystem::path path = dir / c.file;
    brink::io::WriteOptions options;
    options.compress = c.compress;
    const double write_s = best_of_3([&] { brink::io::write_particles(path, data, labels, options); });
    std::size_t read_count = 0;
    const double read_s = best_of_3([&] { read_count = brink::io::read_particles(path).size(); });
    const double mb = megabytes(path);
    fmt::print("{:<26} {:>8.1f} {:>10.3f} {:>10.0f} {:>10.3f} {:>10.0f}\n", c.name, mb, write_s, mb / write_s,
               read_s, mb / read_s);
    if (read_count != particle_count) return 1;
    std::filesystem::remove(path);
  }

  // Files from elsewhere (VTK's inline-binary writer, say): brink's read, then the XML parse alone with
  // expat (stopping at AppendedData) and with pugixml (a whole in-memory DOM; raw appended data is not
  // XML, so it cannot take those files at all).
  for (int a = 2; a < argc; ++a) {
    const std::filesystem::path path = argv[a];
    const double read_s = best_of_3([&] { (void)brink::io::read_particles(path); });
    const brink::io::FileBytes bytes(path);
    const double expat_s = best_of_3([&] {
      brink::io::parse_xml(
          path, bytes.view(),
          [](const brink::io::XmlTag& tag) {
            return tag.name == "AppendedData" ? brink::io::XmlNext::stop : brink::io::XmlNext::go_on;
          },
          [](const brink::io::XmlTag&) {});
    });
    std::string copy(bytes.view());
    double pugi_s = 0.0;
    bool pugi_ok = true;
    pugi_s = best_of_3([&] {
      std::string buffer = copy;  // parse_buffer_inplace writes into it
      pugi::xml_document document;
      pugi_ok = document.load_buffer_inplace(buffer.data(), buffer.size()).status == pugi::status_ok;
    });
    const double mb = megabytes(path);
    fmt::print("{}: {:.1f} MB, brink read {:.3f} s = {:.0f} MB/s; XML pass: expat {:.3f} s, pugixml {} s\n",
               path.filename().string(), mb, read_s, mb / read_s, expat_s,
               pugi_ok ? fmt::format("{:.3f}", pugi_s) : "(fails)");
  }
  return 0;
}

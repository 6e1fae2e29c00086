#include "io/core/particle_pipe.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/huge_pages.hpp"

namespace brink::io {

namespace {

template <typename T>
void send_value(ChildOutput& out, const T& value) {
  out.write(&value, sizeof value);
}

template <typename T>
T receive_value(ChildInput& in) {
  T value{};
  in.read(&value, sizeof value);
  return value;
}

void send_bytes(ChildOutput& out, const void* data, std::uint64_t size) {
  send_value(out, size);
  out.write(data, size);
}

}  // namespace

void send_particles(ChildOutput& out, const ParticleData& data) {
  send_value(out, std::int32_t{data.dim});
  send_bytes(out, data.coordinates.data(), data.coordinates.size() * sizeof(double));
  send_value(out, std::uint8_t{data.time.has_value()});
  send_value(out, data.time.value_or(0.0));
  const std::vector<Attribute> none;
  const std::vector<Attribute>& items = data.attributes ? data.attributes->items : none;
  send_value(out, std::uint8_t{data.attributes != nullptr});
  send_value(out, std::uint64_t{items.size()});
  for (const Attribute& a : items) {
    send_bytes(out, a.name.data(), a.name.size());
    send_value(out, a.type);
    send_value(out, std::int32_t{a.components});
    send_value(out, a.role);
    send_bytes(out, a.bytes.data(), a.bytes.size());
  }
}

ParticleData receive_particles(ChildInput& in) {
  ParticleData data;
  data.dim = receive_value<std::int32_t>(in);
  const auto coordinate_bytes = receive_value<std::uint64_t>(in);
  resize_huge(data.coordinates, coordinate_bytes / sizeof(double));
  in.read(data.coordinates.data(), coordinate_bytes);
  const bool has_time = receive_value<std::uint8_t>(in) != 0;
  const auto time = receive_value<double>(in);
  if (has_time) data.time = time;
  const bool has_attributes = receive_value<std::uint8_t>(in) != 0;
  auto store = std::make_shared<AttributeStore>();
  store->items.resize(receive_value<std::uint64_t>(in));
  for (Attribute& a : store->items) {
    a.name.resize(receive_value<std::uint64_t>(in));
    in.read(a.name.data(), a.name.size());
    a.type = receive_value<AttributeType>(in);
    a.components = receive_value<std::int32_t>(in);
    a.role = receive_value<AttributeRole>(in);
    resize_huge(a.bytes, receive_value<std::uint64_t>(in));
    in.read(a.bytes.data(), a.bytes.size());
  }
  if (has_attributes) data.attributes = std::move(store);
  return data;
}

}  // namespace brink::io

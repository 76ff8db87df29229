// recorded CDR back into picket's C structs (the replay's decoder): a sample Cyclone serialised reads back
// field for field; cut short, a lying string length or a bad encapsulation is refused, never read past
#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "cdr_decode.hpp"
#include "picket/wire/topics.hpp"

using picket::recorder::decode_cdr;

namespace {

// a little-endian XCDR1 buffer built by hand: encapsulation, then fields at their CDR alignment
struct Cdr {
  std::vector<std::uint8_t> b{0x00, 0x01, 0x00, 0x00};
  void align(std::size_t n) {
    while ((b.size() - 4) % n != 0) b.push_back(0);
  }
  template <class T>
  void put(T v) {
    align(sizeof(T));
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    b.insert(b.end(), raw, raw + sizeof(T));
  }
  void str(const std::string& s, std::uint32_t claimed_len = 0) {
    put<std::uint32_t>(claimed_len != 0 ? claimed_len : static_cast<std::uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
};

Cdr event(const std::string& subject, std::uint32_t claimed_len = 0) {
  Cdr c;
  c.put<std::uint64_t>(7);       // seq
  c.put<std::int64_t>(64000000);  // sim_time_ns
  c.put<std::uint64_t>(1);       // frame
  c.put<std::uint32_t>(picket_msg_EVENT_COLLISION);
  c.put<std::uint32_t>(3);       // robot_id
  c.put<std::uint64_t>(99);      // session
  c.str(subject, claimed_len);
  c.str("detail");
  return c;
}

}  // namespace

TEST_CASE("recorded CDR decodes to the sample that was sent", "[cdr]") {
  std::string error;
  const Cdr c = event("robot_3 wall_north");
  auto d = decode_cdr(picket::wire::TypeSupport<picket_msg_SimEvent>::descriptor(), c.b, error);
  INFO(error);
  REQUIRE(d.has_value());
  const auto& e = d->as<picket_msg_SimEvent>();
  CHECK(e.seq == 7);
  CHECK(e.sim_time_ns == 64000000);
  CHECK(e.kind == picket_msg_EVENT_COLLISION);
  CHECK(e.robot_id == 3);
  CHECK(e.session == 99);
  CHECK(std::string(e.subject) == "robot_3 wall_north");
  CHECK(std::string(e.detail) == "detail");
}

TEST_CASE("bad recorded CDR is refused with a reason", "[cdr]") {
  const auto* desc = picket::wire::TypeSupport<picket_msg_SimEvent>::descriptor();
  std::string error;
  const Cdr good = event("x");
  for (std::size_t cut = 0; cut < good.b.size(); ++cut) {
    std::vector<std::uint8_t> shorter(good.b.begin(), good.b.begin() + static_cast<std::ptrdiff_t>(cut));
    CHECK_FALSE(decode_cdr(desc, shorter, error).has_value());
  }
  // a string that says it is longer than the message
  CHECK_FALSE(decode_cdr(desc, event("x", 1000000).b, error).has_value());
  CHECK(error.find("picket::msg::SimEvent") != std::string::npos);
  // an enum value the type does not have
  Cdr bad_kind = event("x");
  bad_kind.b[4 + 24] = 200;
  CHECK_FALSE(decode_cdr(desc, bad_kind.b, error).has_value());
  // not plain CDR (a parameter list, XCDR2)
  Cdr pl = event("x");
  pl.b[1] = 0x03;
  CHECK_FALSE(decode_cdr(desc, pl.b, error).has_value());
  CHECK(error.find("encapsulation") != std::string::npos);
}

// SPDX-License-Identifier: MIT
// The binary format of a scene's result (result_codec.h): fixed-width little-endian fields, no dependencies.
#include "crosscheck/workers/result_codec.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pba::crosscheck {
namespace {
constexpr char kMagic[4] = {'P', 'B', 'A', 'R'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kStateBytes = 8 * 8;  // position, velocity, angle, angular velocity
// The states, most of the bytes, are copied as they are where doubles are little-endian already.
#if defined(__BYTE_ORDER__) && defined(__ORDER_LITTLE_ENDIAN__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr bool kLittleEndian = true;
#else
constexpr bool kLittleEndian = false;
#endif

/// Where the bytes go: counted only, appended to a string, or buffered and passed on in chunks.
struct CountSink {
  std::uint64_t n = 0;
  void put(const char*, std::size_t k) { n += k; }
};
struct StringSink {
  std::string& s;
  void put(const char* p, std::size_t k) { s.append(p, k); }
};
struct ChunkSink {
  const std::function<void(const char*, std::size_t)>& write;
  std::string buffer;
  std::size_t chunk;
  void put(const char* p, std::size_t k) {
    if (buffer.size() + k > chunk) flush();
    if (k >= chunk) write(p, k);  // a string longer than a chunk goes as it is
    else buffer.append(p, k);
  }
  void flush() {
    if (!buffer.empty()) write(buffer.data(), buffer.size());
    buffer.clear();
  }
};

template <class Sink>
class Writer {
 public:
  explicit Writer(Sink& sink) : sink_(sink) {}
  void u8(std::uint8_t v) {
    const char c = static_cast<char>(v);
    sink_.put(&c, 1);
  }
  void u32(std::uint32_t v) {
    char b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<char>(static_cast<std::uint8_t>(v >> (8 * i)));
    sink_.put(b, sizeof b);
  }
  void u64(std::uint64_t v) {
    char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<char>(static_cast<std::uint8_t>(v >> (8 * i)));
    sink_.put(b, sizeof b);
  }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void str(const std::string& v) {
    u64(v.size());
    sink_.put(v.data(), v.size());
  }
  void state(const BodyState& b) {
    const double v[8] = {b.position.x(), b.position.y(), b.position.z(), b.velocity.x(), b.velocity.y(), b.velocity.z(),
                         b.angle, b.angularVelocity};
    char out[kStateBytes];
    if (kLittleEndian) {
      std::memcpy(out, v, sizeof out);
    } else {
      for (std::size_t k = 0; k < 8; ++k) {
        std::uint64_t bits;
        std::memcpy(&bits, &v[k], sizeof bits);
        for (std::size_t i = 0; i < 8; ++i) out[8 * k + i] = static_cast<char>(static_cast<std::uint8_t>(bits >> (8 * i)));
      }
    }
    sink_.put(out, sizeof out);
  }
 private:
  Sink& sink_;
};

template <class Sink>
void encodeTo(Sink& sink, const SceneResult& r, std::uint64_t total) {
  Writer<Sink> w(sink);
  sink.put(kMagic, sizeof kMagic);
  w.u32(kVersion);
  w.u64(total);
  w.u64(r.profiles.size());
  for (const std::string& p : r.profiles) w.str(p);
  w.u64(r.runs.size());
  for (const Trajectory& tr : r.runs) {
    w.str(tr.profile);
    w.u8(static_cast<std::uint8_t>(tr.status));
    w.str(tr.message);
    w.str(tr.settings);
    w.f64(tr.dt);
    w.u64(tr.bodyCount);
    w.u64(tr.states.size());
    for (const BodyState& b : tr.states) w.state(b);
  }
  w.u64(r.rows.size());
  for (const Row& row : r.rows) {
    for (const std::string* s : {&row.scene, &row.engine, &row.check, &row.quantity}) w.str(*s);
    for (double v : {row.measured, row.reference, row.deviation, row.tolerance}) w.f64(v);
    for (const std::string* s : {&row.unit, &verdictText(row.verdict), &row.note}) w.str(*s);
    w.u64(row.checkIndex);
  }
}

std::uint64_t encodedLength(const SceneResult& r) {
  CountSink c;
  encodeTo(c, r, 0);
  return c.n;
}

/// Reads the fields from a source through a buffer; the header's length bounds every count and string.
class Reader {
 public:
  explicit Reader(const ByteSource& read) : read_(read), buf_(kBuffer) {}
  std::uint8_t u8() {
    need(1);
    return static_cast<std::uint8_t>(buf_[at_++]);
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(buf_[at_++])) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(buf_[at_++])) << (8 * i);
    return v;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string str() {
    const std::size_t n = count(1);
    std::string v;
    v.reserve(n);
    while (v.size() < n) {
      need(1);
      const std::size_t k = std::min(n - v.size(), end_ - at_);
      v.append(buf_.data() + at_, k);
      at_ += k;
    }
    return v;
  }
  BodyState state() {
    double v[8];
    if (kLittleEndian) {
      need(kStateBytes);
      std::memcpy(v, buf_.data() + at_, kStateBytes);
      at_ += kStateBytes;
    } else {
      for (double& x : v) x = f64();
    }
    BodyState b;
    b.position = Vec3(v[0], v[1], v[2]);
    b.velocity = Vec3(v[3], v[4], v[5]);
    b.angle = v[6];
    b.angularVelocity = v[7];
    return b;
  }
  void bytes(char* out, std::size_t n) {
    need(n);
    std::memcpy(out, buf_.data() + at_, n);
    at_ += n;
  }
  /// From the header on, the announced length: what is left of it bounds every count.
  void setTotal(std::uint64_t total) { total_ = total; }
  std::uint64_t consumed() const { return offset_ + at_; }
  /// A count of items of at least `itemBytes` bytes each, checked against what is left: bad input never makes
  /// a huge allocation.
  std::size_t count(std::size_t itemBytes) {
    const std::uint64_t n = u64();
    if (n > (total_ - std::min(total_, consumed())) / itemBytes)
      fail("a count of " + std::to_string(n) + " items runs past the announced end");
    return static_cast<std::size_t>(n);
  }
  /// Whether the source has nothing after what has been read.
  bool atEnd() {
    if (at_ < end_) return false;
    char c;
    return pull(&c, 1) == 0;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("bad result bytes at offset " + std::to_string(consumed()) + ": " + why);
  }

 private:
  static constexpr std::size_t kBuffer = std::size_t{1} << 18;
  /// At least n (≤ kBuffer) bytes in the buffer, or the input is truncated.
  void need(std::size_t n) {
    if (end_ - at_ >= n) return;
    std::memmove(buf_.data(), buf_.data() + at_, end_ - at_);
    offset_ += at_;
    end_ -= at_;
    at_ = 0;
    while (end_ < n) {
      const std::size_t k = pull(buf_.data() + end_, buf_.size() - end_);
      if (k == 0) fail("truncated");
      end_ += k;
    }
  }
  std::size_t pull(char* to, std::size_t n) {
    const std::size_t k = read_(to, n);
    if (k > n) throw std::logic_error("decodeResult: the source returned more bytes than asked for");
    return k;
  }
  const ByteSource& read_;
  std::vector<char> buf_;
  std::size_t at_ = 0, end_ = 0;  // unread bytes: buf_[at_, end_)
  std::uint64_t offset_ = 0;      // of buf_[0] in the input
  std::uint64_t total_ = ~std::uint64_t{0};
};
}  // namespace

std::string encodeResult(const SceneResult& r) {
  const std::uint64_t total = encodedLength(r);
  std::string s;
  s.reserve(static_cast<std::size_t>(total));
  StringSink sink{s};
  encodeTo(sink, r, total);
  return s;
}

void encodeResult(const SceneResult& r, const std::function<void(const char*, std::size_t)>& write, std::size_t chunk) {
  ChunkSink sink{write, std::string(), chunk > 0 ? chunk : 1};
  sink.buffer.reserve(sink.chunk);
  encodeTo(sink, r, encodedLength(r));
  sink.flush();
}

SceneResult decodeResult(const std::string& bytes, const SceneFile& file) {
  std::size_t at = 0;
  return decodeResult(ByteSource([&](char* to, std::size_t n) {
                        const std::size_t k = std::min(n, bytes.size() - at);
                        std::memcpy(to, bytes.data() + at, k);
                        at += k;
                        return k;
                      }),
                      file);
}

SceneResult decodeResult(const ByteSource& read, const SceneFile& file) {
  Reader rd(read);
  char magic[sizeof kMagic];
  rd.bytes(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0) rd.fail("not a crosscheck result (bad magic)");
  const std::uint32_t version = rd.u32();
  if (version != kVersion) rd.fail("format version " + std::to_string(version) + ", expected " + std::to_string(kVersion));
  const std::uint64_t total = rd.u64();
  if (total < kResultHeaderBytes) rd.fail("the header announces " + std::to_string(total) + " bytes");
  rd.setTotal(total);
  SceneResult r;
  r.file = file;
  r.profiles.resize(rd.count(8));
  for (std::string& p : r.profiles) p = rd.str();
  r.runs.resize(rd.count(8 + 1 + 8 + 8 + 8 + 8 + 8));
  for (Trajectory& tr : r.runs) {
    tr.profile = rd.str();
    const std::uint8_t status = rd.u8();
    if (status > static_cast<std::uint8_t>(RunStatus::Error)) rd.fail("unknown run status " + std::to_string(status));
    tr.status = static_cast<RunStatus>(status);
    tr.message = rd.str();
    tr.settings = rd.str();
    tr.dt = rd.f64();
    tr.bodyCount = static_cast<std::size_t>(rd.u64());
    const std::size_t n = rd.count(kStateBytes);
    tr.states.reserve(n);
    for (std::size_t i = 0; i < n; ++i) tr.states.push_back(rd.state());
  }
  r.rows.resize(rd.count(7 * 8 + 4 * 8 + 8));
  for (Row& row : r.rows) {
    for (std::string* s : {&row.scene, &row.engine, &row.check, &row.quantity}) *s = rd.str();
    for (double* v : {&row.measured, &row.reference, &row.deviation, &row.tolerance}) *v = rd.f64();
    row.unit = rd.str();
    const std::string verdict = rd.str();
    const std::optional<Verdict> v = verdictFromText(verdict);
    if (!v) rd.fail("a row's verdict '" + verdict + "' is none of the verdicts");
    row.verdict = *v, row.note = rd.str();
    row.checkIndex = static_cast<std::size_t>(rd.u64());
  }
  if (rd.consumed() != total) rd.fail("the result is not the " + std::to_string(total) + " bytes its header announces");
  if (!rd.atEnd()) rd.fail("bytes after the end of the result");
  return r;
}

}  // namespace pba::crosscheck

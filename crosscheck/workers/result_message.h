// SPDX-License-Identifier: MIT
// A scene's result as one message, from a worker process to the parent (parallel.h): CBOR (RFC 8949), written and
// read by nlohmann-json.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "crosscheck/checks/scene_result.h"
#include "crosscheck/metrics/trajectory.h"

namespace pba::crosscheck {

/// The version of the message's fields, in the message: a message of another version is refused.
constexpr int kResultMessageVersion = 3;

/// The most a result's message may be: the states a scene may hold at the loader's limit, sampled at most once
/// more for the plots and the replay; more is a worker gone wrong (or a shard's file that is not one), not read.
extern const std::size_t kMaxResultMessageBytes;

/// The result's profiles, runs (as reportedRuns() made them: outcome and sampled states), rows and run seconds, as a
/// CBOR map.
/// Every double comes back bit for bit: CBOR keeps a float of 64 bits, or of 32 or 16 when that holds the same
/// value (so -0.0, subnormals and infinities too); a NaN comes back a NaN (the report prints every NaN as "").
/// `r.file` is not in it.
std::string encodeResult(const SceneResult& r);

/// The result in `bytes`, with `file` (the scene it was run on) as its `file`. Throws std::runtime_error on bytes
/// that are not such a message: truncated, followed by more, of another version, a field missing or of another
/// type, or states that do not fill their bodies.
SceneResult decodeResult(const std::string& bytes, const SceneFile& file);

/// Where readMessage() reads: puts up to `n` bytes at `to` and returns how many; 0 at the end.
using ByteSource = std::function<std::size_t(char* to, std::size_t n)>;
/// Where writeRun() writes: every one of `n` bytes at `from`, or a throw.
using ByteSink = std::function<void(const char* from, std::size_t n)>;

/// The most states a run's message may carry, in bytes: those of a run at the loader's limit.
extern const std::size_t kMaxRunMessageBytes;

/// A whole engine run, every state, as one message: from a worker that made it ahead of its scene's case to the
/// parent (parallel.h), written in pieces as it goes (a run may be hundreds of MB; no copy of it is made). Every
/// double goes as its 8 bytes: it comes back bit for bit (both ends are forks of one process).
void writeRun(const Trajectory& tr, const ByteSink& write);

/// The run that `read` sends, read to its end. Throws std::runtime_error on bytes that are not such a message
/// (truncated, followed by more, a status out of range, more states than kMaxRunMessageBytes, states that do not
/// fill their bodies); exceptions thrown by `read` are passed on.
Trajectory readRun(const ByteSource& read);

/// Every byte of `read` to its end (a worker's pipe), in pieces as they come. Throws std::runtime_error, having
/// read `read` to its end, when there are more than `maxBytes`; exceptions thrown by `read` are passed on.
std::string readMessage(const ByteSource& read, std::size_t maxBytes);

}  // namespace pba::crosscheck

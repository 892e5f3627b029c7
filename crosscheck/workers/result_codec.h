// SPDX-License-Identifier: MIT
// A scene's result as bytes and back, bit-exact: how a worker process hands its result to the parent (parallel.h).
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "crosscheck/checks/scene_result.h"

namespace pba::crosscheck {

/// Bytes of the header: the magic "PBAR", the format version (u32) and the total length in bytes (u64).
constexpr std::size_t kResultHeaderBytes = 16;

/// The result's profiles, runs (every state) and rows in a small binary format: the header, then little-endian
/// integers, doubles as their raw bits and strings prefixed by their length. `r.file` is not encoded.
std::string encodeResult(const SceneResult& r);
/// The same bytes, handed to `write` in pieces of at most `chunk` bytes, without holding them all (a result can
/// be hundreds of MB). An exception thrown by `write` stops the encoding and is passed on.
void encodeResult(const SceneResult& r, const std::function<void(const char*, std::size_t)>& write,
                  std::size_t chunk = std::size_t{1} << 20);

/// The result encoded by encodeResult(), with `file` (the scene it was run on) attached as its `file`. Throws
/// std::runtime_error on bytes that are truncated, carry another magic or version, or do not end where they should.
SceneResult decodeResult(const std::string& bytes, const SceneFile& file);

/// Where a streamed decodeResult() reads: puts up to `n` bytes at `to` and returns how many; 0 at the end.
using ByteSource = std::function<std::size_t(char* to, std::size_t n)>;
/// The same, read from `read` until its end without holding all the bytes (a worker's pipe). Exceptions thrown by
/// `read` are passed on.
SceneResult decodeResult(const ByteSource& read, const SceneFile& file);

}  // namespace pba::crosscheck

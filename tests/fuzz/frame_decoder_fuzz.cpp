// SPDX-License-Identifier: MIT
// Fuzz target: the MAVLink 2 frame decoder. The input's front is the byte stream, its back the
// chunk sizes it is pushed in (FuzzedDataProvider takes integers from the end); every frame found
// goes through decodeMessage. Invariants: the frames do not depend on how the stream was chunked
// (the same bytes pushed at once give the same frames), the stats count what push returned, and a
// CRC-checked frame of a known id decodes.
// The signed path: the same chunks go to decoders with a fixed key (fuzz_signing.h; the signed
// seeds verify with it). They too must not depend on the chunking; they return only signed frames
// and RADIO_STATUS; and they frame exactly as the decoder without a key does (the policy drops
// whole frames, never changes the resynchronisation). Then every message found is signed again by
// an encoder whose wall clock is fuzz-chosen (it may go backwards): a fresh decoder must accept
// all of them, and the same bytes pushed once more are all replays.
#include <cstdint>
#include <tuple>
#include <vector>

#include "fuzz_signing.h"
#include "fuzz_support.h"
#include "planner/link/frame_codec.h"

namespace {

using bd::mav::DecoderStats;
using bd::mav::Frame;
using bd::mav::FrameDecoder;
using bd::mav::SigningClock;
using bd::mav::SigningTime;

using Key = std::tuple<std::uint32_t, std::uint8_t, std::uint8_t, std::uint8_t, bool,
                       std::vector<std::uint8_t>>;

Key keyOf(const Frame& f) {
  return {f.msgid, f.seq, f.sysid, f.compid, f.crcChecked, f.payload};
}

struct KeyedDecoder {  // a decoder with the fuzz key, its clock fixed at kSigningFuzzTime
  SigningClock clock{[] { return bd::fuzz::kSigningFuzzTime; }};
  FrameDecoder decoder;
  std::vector<Key> frames;
  KeyedDecoder() { decoder.setVerification(bd::fuzz::signingFuzzKey(), &clock); }
  void push(std::span<const std::uint8_t> bytes) {
    for (const Frame& f : decoder.push(bytes)) {
      BD_FUZZ_CHECK((f.incompatFlags & bd::mav::kIncompatSigned) != 0 ||
                    f.msgid == bd::mav::kRadioStatusId);
      frames.push_back(keyOf(f));
    }
  }
};

std::uint64_t droppedByPolicy(const DecoderStats& s) {
  return s.signedDropped + s.unsignedDropped + s.badSignature + s.replayed + s.staleTimestamp;
}

// The messages found, signed again with fuzz-chosen wall times (from each frame's seq byte, in
// steps of 0.1 s around kSigningFuzzTime, so they jump back and forth): all verify, none twice.
void signAgain(const std::vector<bd::mav::Message>& messages,
               const std::vector<std::uint8_t>& seqs) {
  SigningTime wall = bd::fuzz::kSigningFuzzTime;
  SigningClock senderClock([&wall] { return wall; });
  bd::mav::FrameEncoder encoder(1, 1);
  encoder.setSigning(bd::fuzz::signingFuzzKey(), 2, &senderClock);
  std::vector<std::uint8_t> stream;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    wall = bd::fuzz::kSigningFuzzTime + SigningTime{seqs[i]} * 10'000 - 1'280'000;
    encoder.encode(messages[i], stream);
  }
  KeyedDecoder receiver;
  receiver.push(stream);
  BD_FUZZ_CHECK(receiver.frames.size() == messages.size());
  BD_FUZZ_CHECK(receiver.decoder.stats().signedFrames == messages.size());
  receiver.push(stream);
  BD_FUZZ_CHECK(receiver.frames.size() == messages.size());
  BD_FUZZ_CHECK(receiver.decoder.stats().replayed == messages.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  FrameDecoder chunked;
  KeyedDecoder keyedChunked;
  std::vector<std::uint8_t> stream;
  std::vector<Key> chunkedFrames;
  std::vector<bd::mav::Message> messages;
  std::vector<std::uint8_t> seqs;
  while (in.remaining_bytes() > 0) {
    const auto chunk = in.ConsumeIntegralInRange<std::size_t>(0, 300);
    const auto bytes = in.ConsumeBytes<std::uint8_t>(chunk);
    stream.insert(stream.end(), bytes.begin(), bytes.end());
    keyedChunked.push(bytes);
    for (const auto& frame : chunked.push(bytes)) {
      BD_FUZZ_CHECK((frame.incompatFlags & bd::mav::kIncompatSigned) == 0);  // no key: dropped
      chunkedFrames.push_back(keyOf(frame));
      const auto message = bd::mav::decodeMessage(frame);
      if (frame.crcChecked)
        BD_FUZZ_CHECK(message.has_value());
      else
        BD_FUZZ_CHECK(!message.has_value());
      if (message) {
        messages.push_back(*message);
        seqs.push_back(frame.seq);
      }
    }
  }
  const DecoderStats& plain = chunked.stats();
  BD_FUZZ_CHECK(plain.frames == chunkedFrames.size());

  FrameDecoder whole;
  std::vector<Key> wholeFrames;
  for (const auto& frame : whole.push(stream))
    wholeFrames.push_back(keyOf(frame));
  BD_FUZZ_CHECK(wholeFrames == chunkedFrames);

  KeyedDecoder keyedWhole;
  keyedWhole.push(stream);
  BD_FUZZ_CHECK(keyedWhole.frames == keyedChunked.frames);
  const DecoderStats& keyed = keyedChunked.decoder.stats();
  BD_FUZZ_CHECK(keyed.frames == keyedChunked.frames.size());
  BD_FUZZ_CHECK(keyed.frames + droppedByPolicy(keyed) == plain.frames + droppedByPolicy(plain));
  BD_FUZZ_CHECK(keyed.badCrc == plain.badCrc && keyed.bytesDiscarded == plain.bytesDiscarded &&
                keyed.mavlink1Skipped == plain.mavlink1Skipped);

  signAgain(messages, seqs);
  return 0;
}

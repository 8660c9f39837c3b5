// The two faithful encodings of a genome and its content hash.
//
// Binary (canonical): the bytes that are hashed and stored. Text: readable and diffable,
// one element a line, numbers in shortest round-trip form, so that text -> genome -> text
// and bytes -> genome -> bytes both reproduce their input exactly. Format: docs/genome-format.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/genome/genome.h"
#include "engine/util/status.h"

namespace forage {

// Version 1 holds Sims-controller genomes; version 2 adds the controller's name after the
// version. A Sims genome is always written as version 1, so its bytes and hash never changed.
inline constexpr int kGenomeFormatVersion = 2;
int FormatVersionOf(const Genome& genome);
// The longest controller name a genome may carry.
inline constexpr size_t kMaxControllerNameBytes = 32;
inline constexpr std::string_view kGenomeBinaryMagic = "FGNM";
inline constexpr std::string_view kGenomeTextMagic = "forage-genome";

std::vector<uint8_t> EncodeBinary(const Genome& genome);
// Decodes and checks (CheckGenome); messages give the byte offset. `source_name` prefixes them.
Result<Genome> DecodeBinary(std::string_view bytes, std::string_view source_name);

// The text form, ending with a "hash" line.
std::string EncodeText(const Genome& genome);
// Parses and checks; messages give "source:line:column". A "hash" line, when present, must
// match the content.
Result<Genome> DecodeText(std::string_view text, std::string_view source_name);

// Either encoding, told apart by its first bytes.
Result<Genome> DecodeAny(std::string_view bytes, std::string_view source_name);

// 128-bit XXH3 of the binary encoding, as 32 lowercase hex digits.
std::string ContentHash(const Genome& genome);

// Single text lines, as EncodeText writes them (used to describe structural mutations).
std::string FormatNodeLine(const BlockNode& node, size_t index);
std::string FormatConnectionLine(const Connection& connection, size_t index);
std::string FormatNeuronLine(const Neuron& neuron, size_t index);
std::string FormatInputLine(const Input& input, std::string_view keyword, size_t index);
// "kind scope branch index" of a reference, e.g. "neuron self 0 2".
std::string FormatReference(const Input& input);

}  // namespace forage

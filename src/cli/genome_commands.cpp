#include "cli/genome_commands.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/arguments.h"
#include "cli/file_input.h"
#include "cli/output_file.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/genome_summary.h"
#include "engine/genome/growth.h"
#include "engine/genome/limits.h"
#include "engine/genome/variation.h"
#include "engine/util/number_format.h"

namespace forage::cli {
namespace {

struct Options {
  std::string seed = "1";
  std::string description_file;
  std::string genome_file;
  std::string second_file;
  std::string out_file;
  std::string to_format = "text";
  bool graft = false;
  bool blocks = false;
};

Result<uint64_t> ParseSeed(const std::string& text) {
  std::optional<uint64_t> seed = ParseUint64(text);
  if (!seed) {
    return Status::InvalidInput("--seed: '" + text +
                                "' is not an unsigned 64-bit integer (expected 0 .. "
                                "18446744073709551615)");
  }
  return *seed;
}

Result<Description> LoadDescription(const std::string& path) {
  if (path.empty()) return DefaultDescription();
  Result<std::string> text = ReadInputFile(path, limits::kMaxDescriptionBytes);
  if (!text.ok()) return text.status();
  return ParseDescription(*text, path);
}

Result<Genome> LoadGenome(const std::string& path) {
  Result<std::string> bytes = ReadInputFile(path, limits::kMaxGenomeFileBytes);
  if (!bytes.ok()) return bytes.status();
  return DecodeAny(*bytes, path);
}

std::string EventComment(const MutationEvent& e) {
  std::string line = "# event " + std::string(Name(e.kind)) + " " + e.site;
  if (!e.old_value.empty() || !e.new_value.empty()) {
    line += ": " + (e.old_value.empty() ? std::string("-") : e.old_value) + " -> " +
            (e.new_value.empty() ? std::string("-") : e.new_value);
  }
  return line + "\n";
}

int RunRandom(const Options& o) {
  Result<uint64_t> seed = ParseSeed(o.seed);
  if (!seed.ok()) return Fail(seed.status());
  Result<Description> d = LoadDescription(o.description_file);
  if (!d.ok()) return Fail(d.status());
  RandomStream stream(*seed, Purpose::kRandomGenome);
  const Genome genome = RandomGenome(*d, stream);
  std::cout << "# random genome: seed " << *seed << ", description \"" << d->name << "\"\n"
            << EncodeText(genome);
  return 0;
}

int RunMutate(const Options& o) {
  Result<uint64_t> seed = ParseSeed(o.seed);
  if (!seed.ok()) return Fail(seed.status());
  Result<Description> d = LoadDescription(o.description_file);
  if (!d.ok()) return Fail(d.status());
  Result<Genome> genome = LoadGenome(o.genome_file);
  if (!genome.ok()) return Fail(genome.status());
  const std::string parent_hash = ContentHash(*genome);
  RandomStream stream(*seed, Purpose::kMutation);
  MutationResult result = Mutate(*genome, *d, stream);
  std::cout << "# mutant of " << parent_hash << ": seed " << *seed << ", " << result.events.size()
            << " event(s), " << result.sites_hit << " of " << result.sites << " sites hit\n"
            << EncodeText(*genome);
  for (const MutationEvent& e : result.events) std::cout << EventComment(e);
  return 0;
}

int RunCross(const Options& o) {
  Result<uint64_t> seed = ParseSeed(o.seed);
  if (!seed.ok()) return Fail(seed.status());
  Result<Description> d = LoadDescription(o.description_file);
  if (!d.ok()) return Fail(d.status());
  Result<Genome> first = LoadGenome(o.genome_file);
  if (!first.ok()) return Fail(first.status());
  Result<Genome> second = LoadGenome(o.second_file);
  if (!second.ok()) return Fail(second.status());
  RandomStream stream(*seed, o.graft ? Purpose::kGraft : Purpose::kCrossover);
  RecombinationResult result =
      o.graft ? Graft(*first, *second, *d, stream) : Crossover(*first, *second, *d, stream);
  std::cout << "# " << (o.graft ? "graft" : "crossover") << " of " << ContentHash(*first) << " and "
            << ContentHash(*second) << ": seed " << *seed << "\n"
            << EncodeText(result.child);
  for (const MutationEvent& e : result.events) std::cout << EventComment(e);
  return 0;
}

std::string Vec(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%7.3f %7.3f %7.3f", v.x(), v.y(), v.z());
  return buffer;
}

int RunShow(const Options& o) {
  Result<Description> d = LoadDescription(o.description_file);
  if (!d.ok()) return Fail(d.status());
  Result<Genome> genome = LoadGenome(o.genome_file);
  if (!genome.ok()) return Fail(genome.status());
  const GrowthOptions growth = GrowthOptions::FromDescription(*d);
  const Phenotype phenotype = Grow(*genome, growth);
  const GenomeSummary s = Summarize(*genome, phenotype);
  const Status fits = CheckGenomeAgainst(*genome, *d);

  std::printf("genome      %s\n", s.hash.c_str());
  std::printf("controller  %s\n", genome->controller.c_str());
  std::printf("graph       %u node(s), %u connection(s), %u global neuron(s)\n", s.nodes,
              s.connections, s.global_neurons);
  std::printf(
      "grown       %u block(s)%s, depth %u, %u mirrored\n", s.blocks,
      s.capped ? (" (stopped at the block cap of " + std::to_string(growth.block_cap) + ")").c_str()
               : "",
      s.depth, s.mirrored_blocks);
  std::printf("joints      %u: %u hinge, %u universal; %u degree(s) of freedom\n",
              s.hinges + s.universals, s.hinges, s.universals, s.dofs);
  std::printf(
      "sensors     %u: %u contact, %u joint angle, %u at the root (food angle, food distance)\n",
      s.sensors(), s.contact_sensors, s.angle_sensors, s.root_sensors);
  std::printf("effectors   %u\n", s.effectors);
  std::printf("neurons     %u: %u local in the grown blocks, %u global\n", s.neurons(),
              s.local_neurons, s.global_neurons);
  for (const NeuronTypeInfo& info : AllNeuronTypes()) {
    const uint32_t count = s.neurons_by_type[static_cast<size_t>(info.type)];
    if (count > 0) std::printf("  %-14s %u\n", std::string(info.name).c_str(), count);
  }
  std::printf("description \"%s\": %s\n", d->name.c_str(),
              fits.ok() ? "every value within its declared range" : fits.message().c_str());
  if (o.blocks) {
    std::printf("\nblock node parent depth mirror  size (x y z)             position (x y z)\n");
    for (size_t b = 0; b < phenotype.blocks.size(); ++b) {
      const GrownBlock& block = phenotype.blocks[b];
      std::printf("%5zu %4u %6d %5u %6s  %s  %s\n", b, block.node, block.parent, block.depth,
                  block.mirrored ? "yes" : "no", Vec(block.size).c_str(),
                  Vec(block.position).c_str());
    }
  }
  return 0;
}

int RunConvert(const Options& o) {
  Result<Genome> genome = LoadGenome(o.genome_file);
  if (!genome.ok()) return Fail(genome.status());
  std::string bytes;
  if (o.to_format == "binary") {
    const std::vector<uint8_t> binary = EncodeBinary(*genome);
    bytes.assign(binary.begin(), binary.end());
  } else {
    bytes = EncodeText(*genome);
  }
  if (o.out_file.empty() || o.out_file == "-") {
    std::fwrite(bytes.data(), 1, bytes.size(), stdout);
    return 0;
  }
  OutputGuard guard;
  guard.ProtectInput(o.genome_file);
  if (Status s = guard.Check("--out", o.out_file); !s.ok()) return Fail(s);
  if (Status s = WriteOutputFile(o.out_file, bytes); !s.ok()) return Fail(s);
  return 0;
}

int RunDescriptionShow(const Options& o) {
  if (o.description_file.empty()) {
    std::cout << default_description_text();
    return 0;
  }
  Result<Description> d = LoadDescription(o.description_file);
  if (!d.ok()) return Fail(d.status());
  std::printf("description \"%s\" (%s): valid\n", d->name.c_str(), d->source.c_str());
  std::printf("  controller %s, rate %s, block cap %u, %zu neuron type(s)\n", d->controller.c_str(),
              FormatDouble(d->rate).c_str(), d->block_cap, d->neuron_types.size());
  return 0;
}

}  // namespace

void AddGenomeCommands(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<Options>();
  const char* kDescriptionHelp = "Genome description file (default: the built-in sims-walker)";

  CLI::App* genome = app.add_subcommand("genome", "Generate, vary and inspect genomes");
  genome->require_subcommand(1);

  CLI::App* random = genome->add_subcommand("random", "Print a random genome in text form");
  random->add_option("--seed", options->seed, "Root seed (unsigned 64-bit)")->capture_default_str();
  random->add_option("--description", options->description_file, kDescriptionHelp)
      ->check(NonEmptyPath());
  random->callback([options, exit_code] { *exit_code = RunRandom(*options); });

  CLI::App* mutate = genome->add_subcommand("mutate", "Print a mutant and its mutation events");
  mutate->add_option("FILE", options->genome_file, "Parent genome (text or binary; - for stdin)")
      ->check(NonEmptyPath())
      ->required();
  mutate->add_option("--seed", options->seed, "Root seed (unsigned 64-bit)")->required();
  mutate->add_option("--description", options->description_file, kDescriptionHelp)
      ->check(NonEmptyPath());
  mutate->callback([options, exit_code] { *exit_code = RunMutate(*options); });

  CLI::App* cross = genome->add_subcommand("cross", "Print the recombination of two genomes");
  cross->add_option("A", options->genome_file, "First parent (keeps the root)")
      ->check(NonEmptyPath())
      ->required();
  cross->add_option("B", options->second_file, "Second parent")->check(NonEmptyPath())->required();
  cross->add_option("--seed", options->seed, "Root seed (unsigned 64-bit)")->required();
  cross->add_flag("--graft", options->graft, "Graft B into A instead of crossing over");
  cross->add_option("--description", options->description_file, kDescriptionHelp)
      ->check(NonEmptyPath());
  cross->callback([options, exit_code] { *exit_code = RunCross(*options); });

  CLI::App* show = genome->add_subcommand("show", "Summarise a genome and its grown body");
  show->add_option("FILE", options->genome_file, "Genome (text or binary; - for stdin)")
      ->check(NonEmptyPath())
      ->required();
  show->add_option("--description", options->description_file, kDescriptionHelp)
      ->check(NonEmptyPath());
  show->add_flag("--blocks", options->blocks, "Also list every grown block");
  show->callback([options, exit_code] { *exit_code = RunShow(*options); });

  CLI::App* convert = genome->add_subcommand("convert", "Rewrite a genome as text or binary");
  convert->add_option("FILE", options->genome_file, "Genome (text or binary; - for stdin)")
      ->check(NonEmptyPath())
      ->required();
  convert->add_option("--to", options->to_format, "text or binary")
      ->check(CLI::IsMember({"text", "binary"}))
      ->capture_default_str();
  convert->add_option("--out", options->out_file, "Output file (default: stdout)")
      ->check(NonEmptyPath());
  convert->callback([options, exit_code] { *exit_code = RunConvert(*options); });

  CLI::App* description = app.add_subcommand("description", "Genome description files");
  description->require_subcommand(1);
  CLI::App* dshow =
      description->add_subcommand("show", "Print the built-in description, or check the one given");
  dshow->add_option("FILE", options->description_file, "Description to check")
      ->check(NonEmptyPath());
  dshow->callback([options, exit_code] { *exit_code = RunDescriptionShow(*options); });
}

}  // namespace forage::cli

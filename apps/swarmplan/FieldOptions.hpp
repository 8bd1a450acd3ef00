#pragma once
// The field options `partition` and `path` share: --field with --layer, --feature and --datum
// (gis/GeographicField.hpp), and the line that reports a geographic field's datum.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <iosfwd>
#include <string>

#include "swarmplan/gis/GeographicField.hpp"

namespace swarmplan::cli {

struct FieldArgs {
  std::string field;
  std::string layer;
  std::string feature;
  std::string datum;
};

/// Adds --field (required), --layer, --feature and --datum to `cmd`.
void addFieldOptions(CLI::App& cmd, FieldArgs& args);
/// Parses --datum and loads the field; every error is an InputError naming the option.
[[nodiscard]] LoadedField loadFieldArgs(const FieldArgs& args, std::uint64_t seed);
/// "datum: LAT, LON, ALT m (the field's centroid)" for a field with a datum; nothing otherwise.
void printDatum(const LoadedField& field, std::ostream& out);

}  // namespace swarmplan::cli

// luster-convert: the checks made before any conversion work (no decoding, no device): every
// input is a readable file, the output folder is writable, and no output would replace an input.
#pragma once

#include "inputs.h"

#include <string>
#include <vector>

namespace luster::convert {

/// An input path with the role it plays ("diffuse", "--layers", "--constraints", ...).
struct NamedPath {
  std::string role, path;
};

/// The input files of `set` with their roles.
std::vector<NamedPath> namedInputs(const InputSet& set);

/// Each path names a regular, readable file (checkInputPath); the first that does not is the error.
bool checkInputsExist(const std::vector<NamedPath>& inputs, std::string& error);

/// Refuses when an output (`dir`/name for each of `names`, or an extra path in `extra`) resolves to
/// one of `inputs` (same path after resolving `.`, `..` and symbolic links, or the same file through
/// a hard link): the message names both.
bool checkOutputsSpareInputs(const std::vector<NamedPath>& inputs, const std::string& dir,
                             const std::vector<std::string>& names, const std::vector<std::string>& extra,
                             std::string& error);

/// Creates `dir` (and its parents) if needed and checks that a file can be created in it (a probe
/// file, removed at once). Leaves no file behind.
bool checkOutputFolder(const std::string& dir, std::string& error);

}  // namespace luster::convert

#pragma once
// The job scripts of a farm submission, made from plain template files (packaging/farm/slurm,
// installed in /usr/share/tvm-studio/farm/slurm and built into tvm): @NAME@ placeholders
// replaced by the submission's values, shell-quoted. To adapt them (another scheduler, a
// site's module loads), copy the folder, edit it and pass it as --templates.
#include <filesystem>
#include <map>
#include <string>

#include "app/farm/farm_folder.h"

namespace tvm::farm {

// The template files: common.sh and one script per job.
inline constexpr const char* kTemplateNames[] = {"common.sh",     "track.sbatch", "segment.sbatch",
                                                 "stitch.sbatch", "qa.sbatch",    "summary.sbatch"};

// A template's text from `folder`, or the one built in when `folder` is empty. Throws Error
// naming the file when it cannot be read.
std::string templateText(const std::string& name, const std::filesystem::path& folder = {});

// `text` with every @KEY@ replaced by values.at(KEY). Throws Error naming the template and
// the placeholder when a key has no value.
std::string fillTemplate(const std::string& text, const std::map<std::string, std::string>& values,
                         const std::string& templateName);

// One word for bash: in single quotes unless it needs none.
std::string shellQuoted(const std::string& word);

// Writes <farm>/jobs/ from the templates (atomically, executable) for the jobs the
// submission has: track (segments == 1) or segment and stitch, then qa and summary. Returns
// each job's script path by name (track, segment, stitch, qa, summary).
std::map<std::string, std::filesystem::path> writeJobScripts(
    const Farm& farm, const std::filesystem::path& templates);

}  // namespace tvm::farm

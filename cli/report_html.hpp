#pragma once
// `herbert report DIR... --html OUT/`: a static page, OUT/index.html, with the experiment table,
// each batch's figures (cli/batch_plots.hpp, when its traces were kept) and H.264 videos of up to
// kVideosPerBatch of its failed trials, re-run from their seeds with the video recorder. Each
// batch's files go in OUT/batch-<i>/. The page is built in a temporary directory beside OUT and
// renamed into place, so a failure leaves OUT as it was.

#include <filesystem>
#include <string>
#include <vector>

#include "batch/experiment_report.hpp"

namespace herbert::cli {

/// Failed trials filmed per batch (chosen: enough to see how it fails, cheap to re-run).
inline constexpr std::size_t kVideosPerBatch = 3;

/// Builds the page for the batches in `dirs` (whose table rows are `rows`) and puts it at `out`,
/// replacing an earlier page there. Throws batch::ResultsDbError or InputError on bad input (a
/// batch, its scenario or its traces unreadable, or `out` something other than a page), leaving
/// nothing behind.
void writeHtmlReport(const std::vector<std::string>& dirs, const std::vector<batch::ReportRow>& rows,
                     const std::filesystem::path& out);

}  // namespace herbert::cli

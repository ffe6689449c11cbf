#pragma once
// A sweep's error measure: the RMSE over every pixel and channel of the
// film's means against a reference, in the scene's own linear values (the
// units of the render's estimated error, statistics.hpp's estimate_error).

#include <vermeer/kernel/film.hpp>

#include <filesystem>
#include <vector>

namespace vermeer::cli::sweep {

struct LinearImage {
  int width = 0, height = 0;
  std::vector<double> rgb;  ///< width * height * 3, row-major from the top row
};

LinearImage film_means(const Film& film);

/// Reads a reference image (any format OpenImageIO reads): its transfer
/// curve undone (EXR is linear already), then put in the scene's working
/// space (assumed_gamma; `gamma_correction` false: values as stored, as the
/// render writes them). Throws SweepError naming the file.
LinearImage read_reference(const std::filesystem::path& path, double assumed_gamma, bool gamma_correction);

/// sqrt(mean((a - b)^2)) over all values; throws SweepError on a size mismatch.
double rmse(const LinearImage& a, const LinearImage& b);

}  // namespace vermeer::cli::sweep

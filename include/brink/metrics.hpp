// Implemented in src/exact/ (metrics.cpp).
// Accuracy of a boundary classification against a reference (Sandim et al. 2016, Sec. 4): recall, false
// positive rate and their combination MC.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace brink {

// Confusion counts; "positive" means boundary.
struct ClassificationCounts {
  std::size_t tp = 0;  // boundary, labelled boundary
  std::size_t tn = 0;  // interior, labelled interior
  std::size_t fp = 0;  // interior, labelled boundary
  std::size_t fn = 0;  // boundary, labelled interior

  // Recall = TP / (TP + FN). With no boundary particle in the reference (0/0) nothing was missed, so it
  // is 1.
  double recall() const;
  // False positive rate = FP / (FP + TN). With no interior particle in the reference (0/0) nothing was
  // wrongly flagged, so it is 0.
  double fpr() const;
  // MC = recall * (1 - FPR); 1 is a perfect classification.
  double mc() const;
};

// Counts agreements between `predicted` and `truth`, flag by flag (any non-zero flag means boundary).
// Throws InputError when the two have different sizes.
ClassificationCounts classify(std::span<const std::uint8_t> predicted, std::span<const std::uint8_t> truth);

}  // namespace brink

// robust colour detection for the picket policy: HSV classes, connected components, one sighting
// per blob (two intruders of one colour are two sightings), depth as a low percentile of the blob
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "picket/robot/colour_class.hpp"
#include "picket/robot/colour_segmenter.hpp"
#include "picket/robot/image_view.hpp"

namespace picket::robot {

// what the detector keeps and how it measures a blob
struct BlobDetectorConfig {
  int min_blob_pixels{8};         // smaller components are specks, ignored (at the reference size)
  double reference_pixels{19200}; // image size min_blob_pixels is given for (160 x 120)
  double depth_percentile{0.1};   // a blob's depth: this quantile of its non-zero depth pixels
  bool produce_masks{false};      // also keep one binary mask per class (all its pixels)
};

// Finds the blobs of every colour class in a frame; buffers are reused from frame to frame.
class BlobDetector {
 public:
  // `classes`: one per intruder colour, each judged by its own method (HSV or thesis RGB)
  BlobDetector(std::vector<ColourClass> classes, BlobDetectorConfig config);

  // Fills `out` with one sighting per blob (classes in order, blobs of a class left to right);
  // distance_m is the blob's depth percentile, centroid and box are the blob's. Returns false
  // (and `out` empty) when the view is unusable; never throws on a bad frame.
  bool detect(const ImageView& image, std::vector<ColourSighting>& out);

  // the classes, in order
  const std::vector<ColourClass>& classes() const { return classes_; }
  // one mask per class from the last detect() call (empty Mats unless masks were asked for)
  const std::vector<cv::Mat>& masks() const { return masks_; }

 private:
  std::vector<ColourClass> classes_;
  BlobDetectorConfig config_;
  cv::Mat hsv_;
  cv::Mat mask_;
  cv::Mat labels_;
  cv::Mat stats_;
  cv::Mat centroids_;
  std::vector<cv::Mat> masks_;
  std::vector<std::vector<unsigned>> depths_;  // per label, reused
};

}  // namespace picket::robot

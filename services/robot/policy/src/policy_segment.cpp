// Policy::segment for every policy: the perception step of decide() alone, through the same classes
// and the same perception code. Each call uses a fresh segmenter / detector, so the policy's own
// buffers, masks and state stay exactly as its last decide() left them.
#include "picket/robot/picket_policy.hpp"
#include "picket/robot/thesis_policy.hpp"

namespace picket::robot {

Segmentation ThesisPolicy::segment(const ImageView& image) const {
  // Algorithm 2 as decide() runs it (when no obstacle is near): one pass per class of the config
  ColourSegmenter segmenter(segmenter_.classes(), true);
  std::vector<ColourSighting> sightings;
  Segmentation out;
  out.image_valid = segmenter.segment(image, sightings);
  out.classes = segmenter.classes();
  out.masks = segmenter.masks();
  return out;
}

Segmentation PicketPolicy::segment(const ImageView& image) const {
  // the picket and braitenberg policies: the HSV blob detector's per-class masks (every pixel of the
  // class, before connected components drop specks), with decide()'s classes and blob settings
  BlobDetectorConfig config = params_.blobs;
  config.produce_masks = true;
  BlobDetector detector(detector_.classes(), config);
  std::vector<ColourSighting> sightings;
  Segmentation out;
  out.image_valid = detector.detect(image, sightings);
  out.classes = detector.classes();
  out.masks = detector.masks();
  return out;
}

}  // namespace picket::robot

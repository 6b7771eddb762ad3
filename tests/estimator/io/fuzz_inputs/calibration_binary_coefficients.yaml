camera:
  width: 640
  height: 480
  fx: 609.27549495943379
  fy: 609.27549495943379
  cx: 319.5
  cy: 239.5
  distortion: none
  coeAficients: []
  depth_min_m: 0.29999 319.5
  cy: 239.5
  distortion: none
  coefficients: [‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹‹]
  depth_min_m: 0..00019217999999999999
  ate_hz: 25

%YAML:1.0
---
image_width: 8
image_height: 6
camera_matrix: !!opencv-matrix
   rows: 2000000
   cols: 9000
   dt: d
   data: [ 6.9282032302755097e+00, 0., 3.5000000000000000e+00, 0.,
       6.9282032302755097e+00, 2.5000000000000000e+00, 0., 0., 1. ]
distortion_model: plumb_bob
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
T_base_camera: !!opencv-matrix
   rows: 4
   cols: 4
   dt: d
   data: [ 0., 0., 1., 2.5000000000000000e-01, -1., 0., 0., 0., 0., -1.,
       0., 3.3000000000000002e-01, 0., 0., 0., 1. ]
pixel_centre_convention: "integer (OpenCV): pixel (col,row) has its centre at u=col, v=row"

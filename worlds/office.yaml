# office: a 15.3 x 9.5 m room (interior, x 0..15.3, y 0..9.5) under a 2.8 m ceiling, split by a partition with
# two framed doorways: a west office room with five workstations, bookshelves, a printer, a whiteboard and
# plants, and an east meeting room with a meeting table, bookshelves, a desk by the exit and a coat stand.
# Windows (with frames, mullions and a view outside) on the north and south walls, ceiling light panels
# (one off, one dimmed), skirting, signs and a fire extinguisher in each room. Some pieces repeat (three steel
# cabinets, the sunset poster twice), which makes places look alike, as in real offices.
# Fittings where the robot camera (0.33 m up) would otherwise see bare wall: panel radiators under the windows,
# perimeter trunking with sockets and data outlets, light switches by the doors, notice boards, the east door's
# leaf; the floor is quarter-turned carpet tiles. Clutter low on the walls (a sheet and stickers on a steel
# cabinet, a recycling bin, a fire point, a low binder shelf, archive boxes) where the camera still saw bare metal.
# The path office_tour is a closed loop through both doorways, office_query an open route the other way round
# (image queries); both >= 0.8 m (plus half the robot) clear of everything below 1.5 m
# (tests/sim/recording/image_db_test.cc).
name: office
seed: 5
lighting:
  # Daylight from the south-south-east, 53 degrees up: sun patches under the south windows. Ambient stands for
  # the light bounced around the room (there is no global illumination).
  sun_direction: [-0.25, 0.55, -0.8]
  sun_color: [1.0, 0.95, 0.88]
  ambient: [0.24, 0.24, 0.25]
materials:
  # Carpet tiles, 50 cm, laid quarter-turned (so they look alternately lighter and darker), with flecks.
  - {name: carpet, color: [0.35, 0.38, 0.45], texture: carpet_tiles, texture_scale_m: 1.0, roughness: 1.0}
  - {name: wall, color: [0.88, 0.86, 0.8], texture: painted_wall, texture_scale_m: 2.0}
  - {name: wood, color: [0.62, 0.46, 0.3], texture: wood, texture_scale_m: 0.8, roughness: 0.6}
  - {name: desk_light, color: [0.78, 0.72, 0.6], texture: wood, texture_scale_m: 1.2, texture_seed: 4, roughness: 0.5}
  - {name: steel, color: [0.55, 0.57, 0.6], texture: metal, roughness: 0.35}
  - {name: poster_sunset, color: [0.8, 0.5, 0.3], texture: poster, texture_seed: 11, roughness: 0.5}
  - {name: poster_map, color: [0.5, 0.6, 0.7], texture: poster, texture_seed: 23, roughness: 0.5}
  - {name: poster_team, texture: poster, texture_seed: 31, roughness: 0.5}
  - {name: ceiling, color: [0.86, 0.86, 0.83], texture: tile, texture_scale_m: 2.4, roughness: 0.95}
  - {name: lamp_housing, color: [0.85, 0.85, 0.85], roughness: 0.5}
  - {name: lamp_panel, color: [0.95, 0.95, 0.95], emissive: [1.5, 1.45, 1.35], roughness: 1.0}
  - {name: frame_white, color: [0.9, 0.9, 0.88], roughness: 0.4}
  - {name: skirting, color: [0.22, 0.2, 0.18], roughness: 0.5}
  - {name: view_south, color: [1, 1, 1], texture: window_view, texture_seed: 3, emissive: [0.85, 0.85, 0.85],
     emission: daylight, casts_shadow: false, roughness: 1.0}
  - {name: view_north, color: [1, 1, 1], texture: window_view, texture_seed: 8, emissive: [0.7, 0.7, 0.7],
     emission: daylight, casts_shadow: false, roughness: 1.0}
  - {name: books_1, texture: books, texture_seed: 1, roughness: 0.8}
  - {name: books_2, texture: books, texture_seed: 2, roughness: 0.8}
  - {name: books_3, texture: books, texture_seed: 3, roughness: 0.8}
  - {name: binders_1, texture: binders, texture_seed: 4, roughness: 0.6}
  - {name: binders_2, texture: binders, texture_seed: 5, roughness: 0.6}
  - {name: plastic_dark, color: [0.08, 0.08, 0.09], roughness: 0.4}
  - {name: screen_1, texture: screen, texture_seed: 1, emissive: [0.2, 0.2, 0.2], roughness: 0.2}
  - {name: screen_2, texture: screen, texture_seed: 2, emissive: [0.2, 0.2, 0.2], roughness: 0.2}
  - {name: screen_3, texture: screen, texture_seed: 3, emissive: [0.2, 0.2, 0.2], roughness: 0.2}
  - {name: screen_4, texture: screen, texture_seed: 4, emissive: [0.2, 0.2, 0.2], roughness: 0.2}
  - {name: keyboard, texture: keyboard, texture_seed: 1, roughness: 0.6}
  - {name: fabric_blue, color: [0.12, 0.18, 0.4], texture: carpet, texture_scale_m: 0.3, roughness: 1.0}
  - {name: fabric_red, color: [0.45, 0.1, 0.08], texture: carpet, texture_scale_m: 0.3, texture_seed: 2, roughness: 1.0}
  - {name: fabric_grey, color: [0.3, 0.3, 0.32], texture: carpet, texture_scale_m: 0.3, texture_seed: 3, roughness: 1.0}
  - {name: pot, color: [0.62, 0.33, 0.2], roughness: 0.7}
  - {name: leaves, color: [0.2, 0.4, 0.12], texture: foliage, texture_scale_m: 0.4, roughness: 0.9}
  - {name: whiteboard_1, texture: whiteboard, texture_seed: 1, roughness: 0.25}
  - {name: whiteboard_2, texture: whiteboard, texture_seed: 2, roughness: 0.25}
  - {name: alu, color: [0.7, 0.7, 0.72], texture: metal, roughness: 0.3}
  - {name: printer_body, color: [0.82, 0.82, 0.8], roughness: 0.5}
  - {name: extinguisher_red, color: [0.7, 0.04, 0.03], roughness: 0.3}
  - {name: sign_exit, texture: sign, texture_seed: 0, emissive: [0.15, 0.15, 0.15], roughness: 0.5}
  - {name: sign_room_w, texture: sign, texture_seed: 1, roughness: 0.5}
  - {name: sign_room_e, texture: sign, texture_seed: 5, roughness: 0.5}
  - {name: sign_fire, texture: sign, texture_seed: 2, roughness: 0.5}
  - {name: sign_notice, texture: sign, texture_seed: 3, roughness: 0.5}
  - {name: coat, color: [0.3, 0.2, 0.12], roughness: 0.9}
  # Fittings: panel radiators, perimeter cable trunking with socket and data plates, light switches, notice
  # boards, and the east door's leaf with its handle and kick plate.
  - {name: radiator_1, texture: radiator, texture_seed: 0, roughness: 0.5}
  - {name: radiator_2, texture: radiator, texture_seed: 1, roughness: 0.5}
  - {name: radiator_3, texture: radiator, texture_seed: 4, roughness: 0.5}
  - {name: pipe, color: [0.8, 0.8, 0.78], roughness: 0.4}
  - {name: trunking, color: [0.88, 0.88, 0.86], roughness: 0.4}
  - {name: plate_socket2, texture: wall_plate, texture_seed: 0, roughness: 0.4}
  - {name: plate_switch, texture: wall_plate, texture_seed: 1, roughness: 0.4}
  - {name: plate_switch2, texture: wall_plate, texture_seed: 5, roughness: 0.4}
  - {name: plate_data, texture: wall_plate, texture_seed: 2, roughness: 0.4}
  - {name: plate_socket1, texture: wall_plate, texture_seed: 3, roughness: 0.4}
  - {name: notice_1, texture: notice_board, texture_seed: 1, roughness: 0.9}
  - {name: notice_2, texture: notice_board, texture_seed: 2, roughness: 0.9}
  - {name: label_1, texture: sign, texture_seed: 3, roughness: 0.5}
  - {name: label_2, texture: sign, texture_seed: 7, roughness: 0.5}
  - {name: label_3, texture: sign, texture_seed: 11, roughness: 0.5}
  - {name: door_wood, color: [0.55, 0.42, 0.3], texture: wood, texture_scale_m: 1.0, texture_seed: 7, roughness: 0.6}
  # Office clutter low on the walls, where the robot camera looks: a printed sheet and stickers on a filing
  # cabinet, a paper-recycling bin, archive boxes, a fire point board, a low shelf.
  - {name: print_sheet_1, texture: poster, texture_seed: 47, roughness: 0.7}
  - {name: print_sheet_2, texture: poster, texture_seed: 53, roughness: 0.7}
  - {name: sticker_blue, texture: sign, texture_seed: 9, roughness: 0.4}
  - {name: sticker_red, texture: sign, texture_seed: 14, roughness: 0.4}
  - {name: sticker_green, texture: sign, texture_seed: 12, roughness: 0.4}
  - {name: sign_recycle, texture: sign, texture_seed: 4, roughness: 0.5}
  - {name: sign_fire_point, texture: sign, texture_seed: 6, roughness: 0.5}
  - {name: box_label, texture: sign, texture_seed: 15, roughness: 0.6}
  - {name: box_label_2, texture: sign, texture_seed: 19, roughness: 0.6}
  - {name: bin_blue, color: [0.1, 0.25, 0.55], roughness: 0.5}
  - {name: archive_cardboard, color: [1.0, 0.78, 0.52], texture: concrete, texture_scale_m: 0.6, texture_seed: 2, roughness: 0.9}
terrain:
  material: carpet
  flat: {size: [17, 11.5], origin: [-0.85, -1.0], cell_m: 0.5}
paths:
  - {name: office_tour, material: carpet, width_m: 0.8, closed: true,
     points: [[2.5, 2.0], [12.5, 2.0], [12.5, 7.5], [2.5, 7.5]]}
  # A second, open route for image queries: the other way round (clockwise), on other columns (x = 2.2 and
  # 12.9 instead of 2.5 and 12.5), then back through the south doorway and up the aisle at x = 8.5 between the
  # desk block and the partition, which the tour never drives. Same doorway rows (the only ones with room).
  - {name: office_query, material: carpet, width_m: 0.8, closed: false,
     points: [[2.2, 2.0], [2.2, 7.5], [12.9, 7.5], [12.9, 2.0], [8.5, 2.0], [8.5, 6.0]]}
objects:
  # Outer walls: centre lines 0.1 m outside the interior so the room is exactly 15.3 x 9.5 m. Windows: sill
  # 0.9 m, top 2.2 m; at_m counts from the wall's `from` end.
  - {kind: wall, name: wall_south, material: wall, from: [-0.2, -0.1], to: [15.5, -0.1], height_m: 2.8, thickness_m: 0.2,
     skirting: {material: skirting},
     windows: [{at_m: 1.5, width_m: 1.6, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_south},
               {at_m: 8.8, width_m: 1.4, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_south},
               {at_m: 11.8, width_m: 1.4, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_south},
               {at_m: 14.6, width_m: 1.2, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_south, mullions: 0}]}
  - {kind: wall, name: wall_north, material: wall, from: [-0.2, 9.6], to: [15.5, 9.6], height_m: 2.8, thickness_m: 0.2,
     skirting: {material: skirting},
     windows: [{at_m: 1.5, width_m: 1.4, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_north},
               {at_m: 6.7, width_m: 1.6, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_north, mullions: 2},
               {at_m: 14.1, width_m: 1.4, sill_m: 0.9, top_m: 2.2, frame_material: frame_white, pane_material: view_north}]}
  - {kind: wall, name: wall_west, material: wall, from: [-0.1, -0.1], to: [-0.1, 9.6], height_m: 2.8, thickness_m: 0.2,
     skirting: {material: skirting}}
  - {kind: wall, name: wall_east, material: wall, from: [15.4, -0.1], to: [15.4, 9.6], height_m: 2.8, thickness_m: 0.2,
     skirting: {material: skirting},
     doors: [{at_m: 8.6, width_m: 1.0, height_m: 2.1, frame_material: frame_white}]}
  # Partition at x = 10 with two framed doorways, 2.2 m clear between the jambs as before (lintels at 2.1 m).
  - {kind: wall, name: partition, material: wall, from: [10.0, 0.0], to: [10.0, 9.5], height_m: 2.8, thickness_m: 0.2,
     skirting: {material: skirting},
     doors: [{at_m: 2.0, width_m: 2.3, height_m: 2.1, frame_material: frame_white},
             {at_m: 7.5, width_m: 2.3, height_m: 2.1, frame_material: frame_white}]}
  # Ceiling over everything, and light panels: three by two in the west room, two in the east room, each lighting
  # only its own room. One is off, one dimmed.
  # 1.2 m deep (ceiling and the floor structure above it), so its top is not ground in the MLS map
  # (patches deeper than 1 m are not ground), else global localization would spread particles over it.
  - {kind: box, name: ceiling, material: ceiling, xyz: [7.65, 4.75, 3.4], size: [15.7, 9.9, 1.2]}
  - {kind: ceiling_light, name: lamp_w1, material: lamp_housing, panel_material: lamp_panel, xyz: [1.8, 2.6, 2.8], size: [1.2, 0.6], room: [0, 0, 9.9, 9.5]}
  - {kind: ceiling_light, name: lamp_w2, material: lamp_housing, panel_material: lamp_panel, xyz: [5.0, 2.6, 2.8], size: [1.2, 0.6], room: [0, 0, 9.9, 9.5]}
  - {kind: ceiling_light, name: lamp_w3, material: lamp_housing, panel_material: lamp_panel, xyz: [8.2, 2.6, 2.8], size: [1.2, 0.6], room: [0, 0, 9.9, 9.5], state: off}
  - {kind: ceiling_light, name: lamp_w4, material: lamp_housing, panel_material: lamp_panel, xyz: [1.8, 6.9, 2.8], size: [1.2, 0.6], room: [0, 0, 9.9, 9.5]}
  - {kind: ceiling_light, name: lamp_w5, material: lamp_housing, panel_material: lamp_panel, xyz: [5.0, 6.9, 2.8], size: [1.2, 0.6], room: [0, 0, 9.9, 9.5]}
  - {kind: ceiling_light, name: lamp_w6, material: lamp_housing, panel_material: lamp_panel, xyz: [8.2, 6.9, 2.8], size: [1.2, 0.6], room: [0, 0, 9.9, 9.5]}
  - {kind: ceiling_light, name: lamp_e1, material: lamp_housing, panel_material: lamp_panel, xyz: [12.7, 2.6, 2.8], size: [0.6, 1.2], room: [10.1, 0, 15.3, 9.5]}
  - {kind: ceiling_light, name: lamp_e2, material: lamp_housing, panel_material: lamp_panel, xyz: [12.7, 6.9, 2.8], size: [0.6, 1.2], room: [10.1, 0, 15.3, 9.5], state: dimmed}
  # West room: a block of four workstations inside the loop (users on the outer sides), each set up differently.
  - {kind: workstation, name: desk_1, material: wood, xy: [4.6, 4.2], size: [1.6, 0.8, 0.75], frame_material: plastic_dark,
     screen_material: screen_1, keyboard_material: keyboard, chair_material: fabric_blue, monitors: 2, pedestal: true}
  - {kind: workstation, name: desk_2, material: wood, xy: [6.4, 4.2], size: [1.6, 0.8, 0.75], frame_material: plastic_dark,
     screen_material: screen_2, keyboard_material: keyboard, chair_material: fabric_grey, chair_offset_m: 0.3, chair_yaw_deg: 25}
  - {kind: workstation, name: desk_3, material: desk_light, xy: [4.6, 5.3], rpy_deg: [0, 0, 180], size: [1.6, 0.8, 0.75],
     frame_material: plastic_dark, screen_material: screen_3, keyboard_material: keyboard, chair_material: fabric_red,
     chair_yaw_deg: -15, pedestal: true}
  - {kind: workstation, name: desk_4, material: desk_light, xy: [6.4, 5.3], rpy_deg: [0, 0, 180], size: [1.6, 0.8, 0.75],
     frame_material: plastic_dark, monitors: 0}
  - {kind: plant, name: desk_plant, material: pot, foliage_material: leaves, xyz: [6.9, 5.45, 0.75], on_ground: false,
     height_m: 0.45, pot_radius_m: 0.08}
  - {kind: box, name: desk_4_binders, material: binders_2, xyz: [6.0, 5.5, 0.87], size: [0.35, 0.26, 0.24]}
  # A workstation against the west wall (the user faces the wall) and a whiteboard and the map poster on it.
  - {kind: workstation, name: desk_west, material: wood, xy: [0.45, 4.75], rpy_deg: [0, 0, 90], size: [1.6, 0.8, 0.75],
     frame_material: plastic_dark, screen_material: screen_4, keyboard_material: keyboard, chair_material: fabric_grey}
  - {kind: whiteboard, name: whiteboard_w, material: alu, board_material: whiteboard_1, xyz: [0.0, 2.0, 0.9], size: [1.8, 1.1]}
  # Bookshelves against the south wall, facing north, filled differently; a printer between two of them.
  - {kind: shelf, name: shelf_s1, material: wood, xy: [3.0, 0.25], rpy_deg: [0, 0, 90], size: [0.4, 1.2, 2.0], boards: 5,
     book_materials: [books_1, books_2, binders_1]}
  - {kind: shelf, name: shelf_s2, material: wood, xy: [5.0, 0.25], rpy_deg: [0, 0, 90], size: [0.4, 1.2, 2.0], boards: 5,
     book_materials: [books_3, books_1], book_fill: 0.7}
  - {kind: shelf, name: shelf_s3, material: wood, xy: [7.0, 0.25], rpy_deg: [0, 0, 90], size: [0.4, 1.2, 2.0], boards: 5,
     book_materials: [binders_1, binders_2], book_fill: 0.95}
  - {kind: printer, name: printer, material: printer_body, panel_material: plastic_dark, xy: [4.0, 0.33], rpy_deg: [0, 0, 90], size: [0.5, 0.55, 0.95]}
  # Steel cabinets side by side against the north wall, facing south, with binders on top of one.
  - {kind: cabinet, name: cabinet_1, material: steel, xy: [3.0, 9.2], rpy_deg: [0, 0, -90], size: [0.5, 0.8, 1.2]}
  - {kind: cabinet, name: cabinet_2, material: steel, xy: [3.8, 9.2], rpy_deg: [0, 0, -90], size: [0.5, 0.8, 1.2]}
  - {kind: cabinet, name: cabinet_3, material: steel, xy: [4.6, 9.2], rpy_deg: [0, 0, -90], size: [0.5, 0.8, 1.2]}
  - {kind: box, name: cabinet_binders, material: binders_1, xyz: [3.8, 9.25, 1.32], size: [0.3, 0.6, 0.24]}
  # Plants in the corners, a fire extinguisher by the partition with its sign, room signs by the doorways.
  - {kind: plant, name: plant_nw, material: pot, foliage_material: leaves, xy: [0.35, 9.1], height_m: 1.3, pot_radius_m: 0.22}
  - {kind: plant, name: plant_sw, material: pot, foliage_material: leaves, xy: [0.35, 0.35], height_m: 0.9, pot_radius_m: 0.18}
  - {kind: plant, name: plant_ne_w, material: pot, foliage_material: leaves, xy: [9.55, 9.1], height_m: 1.1, pot_radius_m: 0.2}
  - {kind: fire_extinguisher, name: extinguisher_w, material: extinguisher_red, detail_material: plastic_dark, xy: [9.78, 0.3], rpy_deg: [0, 0, 180]}
  - {kind: poster, name: sign_fire_w, material: sign_fire, xyz: [9.9, 0.3, 1.15], rpy_deg: [0, 0, 180], size: [0.2, 0.2]}
  - {kind: poster, name: sign_room_w, material: sign_room_w, xyz: [9.9, 3.45, 1.45], rpy_deg: [0, 0, 180], size: [0.3, 0.2]}
  - {kind: poster, name: sign_room_e, material: sign_room_e, xyz: [10.1, 6.1, 1.45], rpy_deg: [0, 0, 0], size: [0.3, 0.2]}
  # East room: a meeting table with a chair at each end and a whiteboard on the partition behind it.
  - {kind: desk, name: meeting_table, material: wood, xy: [10.9, 4.75], size: [0.8, 2.0, 0.75]}
  - {kind: chair, name: meeting_chair_s, material: fabric_blue, frame_material: plastic_dark, xy: [10.9, 3.45], rpy_deg: [0, 0, 90]}
  - {kind: chair, name: meeting_chair_n, material: fabric_red, frame_material: plastic_dark, xy: [10.9, 6.05], rpy_deg: [0, 0, -90]}
  - {kind: whiteboard, name: whiteboard_e, material: alu, board_material: whiteboard_2, xyz: [10.1, 4.75, 0.9], size: [2.0, 1.1]}
  # Bookshelves and a desk along the east wall facing west, a cabinet on the south wall, a coat stand in the
  # north-west corner, the exit sign over the east door and a fire extinguisher beside it.
  - {kind: shelf, name: shelf_e1, material: wood, xy: [15.05, 3.0], rpy_deg: [0, 0, 180], size: [0.4, 1.2, 2.0], boards: 5,
     book_materials: [books_2, binders_2, books_3]}
  - {kind: shelf, name: shelf_e2, material: wood, xy: [15.05, 5.5], rpy_deg: [0, 0, 180], size: [0.4, 1.2, 2.0], boards: 5,
     book_materials: [books_1, books_3], book_fill: 0.6}
  - {kind: workstation, name: desk_east, material: desk_light, xy: [14.95, 7.0], rpy_deg: [0, 0, -90], size: [1.2, 0.7, 0.75],
     frame_material: plastic_dark, screen_material: screen_2, keyboard_material: keyboard, chair_material: fabric_blue}
  # A low bookshelf under the east-room poster, facing south: the tour's north-east corner looks at this wall
  # from 2 m, where the poster is above the robot camera's view.
  - {kind: shelf, name: shelf_n_e, material: wood, xy: [12.0, 9.3], rpy_deg: [0, 0, -90], size: [0.4, 1.4, 1.1], boards: 3,
     book_materials: [books_3, binders_1, books_2], book_fill: 0.9}
  - {kind: cabinet, name: cabinet_e, material: steel, xy: [13.0, 0.3], rpy_deg: [0, 0, 90], size: [0.5, 0.8, 1.2]}
  - {kind: plant, name: plant_se, material: pot, foliage_material: leaves, xy: [14.95, 0.4], height_m: 1.2, pot_radius_m: 0.2}
  - {kind: coat_stand, name: coat_stand, material: alu, coat_material: coat, xy: [10.5, 9.1], rpy_deg: [0, 0, 180], height_m: 1.8}
  - {kind: poster, name: poster_4, material: poster_team, xyz: [10.85, 9.5, 0.55], rpy_deg: [0, 0, -90], size: [0.6, 0.8]}
  - {kind: poster, name: sign_exit, material: sign_exit, xyz: [15.3, 8.5, 2.2], rpy_deg: [0, 0, 180], size: [0.4, 0.2]}
  - {kind: fire_extinguisher, name: extinguisher_e, material: extinguisher_red, detail_material: plastic_dark, xy: [15.2, 9.3], rpy_deg: [0, 0, 180]}
  - {kind: poster, name: sign_notice, material: sign_notice, xyz: [15.3, 9.3, 1.3], rpy_deg: [0, 0, 180], size: [0.25, 0.35]}
  # The same poster twice (north wall of each room) and a different one on the west wall.
  - {kind: poster, name: poster_1, material: poster_sunset, xyz: [8.4, 9.5, 1.2], rpy_deg: [0, 0, -90], size: [0.7, 1.0]}
  - {kind: poster, name: poster_2, material: poster_sunset, xyz: [12.5, 9.5, 1.2], rpy_deg: [0, 0, -90], size: [0.7, 1.0]}
  - {kind: poster, name: poster_3, material: poster_map, xyz: [0.0, 7.5, 1.1], rpy_deg: [0, 0, 0], size: [1.0, 0.7]}
  # Panel radiators (15 cm above the floor, 2 cm off the wall) under every window, one on the partition and
  # one on the west wall, each with its flow and return pipes from the floor.
  - {kind: box, name: rad_s1, material: radiator_1, xyz: [1.3, 0.07, 0.45], size: [1.4, 0.1, 0.6]}
  - {kind: cylinder, name: rad_s1_pipe_a, material: pipe, xyz: [0.64, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_s1_pipe_b, material: pipe, xyz: [1.96, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_s2, material: radiator_2, xyz: [8.6, 0.07, 0.45], size: [1.2, 0.1, 0.6]}
  - {kind: cylinder, name: rad_s2_pipe_a, material: pipe, xyz: [8.04, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_s2_pipe_b, material: pipe, xyz: [9.16, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_s3, material: radiator_3, xyz: [11.6, 0.07, 0.45], size: [1.2, 0.1, 0.6]}
  - {kind: cylinder, name: rad_s3_pipe_a, material: pipe, xyz: [11.04, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_s3_pipe_b, material: pipe, xyz: [12.16, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_s4, material: radiator_1, xyz: [14.25, 0.07, 0.45], size: [0.8, 0.1, 0.6]}
  - {kind: cylinder, name: rad_s4_pipe_a, material: pipe, xyz: [13.89, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_s4_pipe_b, material: pipe, xyz: [14.61, 0.06, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_n1, material: radiator_2, xyz: [1.3, 9.43, 0.45], size: [1.2, 0.1, 0.6]}
  - {kind: cylinder, name: rad_n1_pipe_a, material: pipe, xyz: [0.74, 9.44, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_n1_pipe_b, material: pipe, xyz: [1.86, 9.44, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_n2, material: radiator_3, xyz: [6.5, 9.43, 0.45], size: [1.4, 0.1, 0.6]}
  - {kind: cylinder, name: rad_n2_pipe_a, material: pipe, xyz: [5.84, 9.44, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_n2_pipe_b, material: pipe, xyz: [7.16, 9.44, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_n3, material: radiator_1, xyz: [13.9, 9.43, 0.45], size: [1.2, 0.1, 0.6]}
  - {kind: cylinder, name: rad_n3_pipe_a, material: pipe, xyz: [13.34, 9.44, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_n3_pipe_b, material: pipe, xyz: [14.46, 9.44, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_p, material: radiator_2, xyz: [9.83, 4.05, 0.45], size: [0.1, 1.2, 0.6]}
  - {kind: cylinder, name: rad_p_pipe_a, material: pipe, xyz: [9.84, 3.49, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_p_pipe_b, material: pipe, xyz: [9.84, 4.61, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: box, name: rad_w, material: radiator_3, xyz: [0.07, 6.6, 0.4], size: [0.1, 1, 0.5]}
  - {kind: cylinder, name: rad_w_pipe_a, material: pipe, xyz: [0.06, 6.14, 0.085], radius_m: 0.011, height_m: 0.17}
  - {kind: cylinder, name: rad_w_pipe_b, material: pipe, xyz: [0.06, 7.06, 0.085], radius_m: 0.011, height_m: 0.17}
  # Perimeter trunking (10 cm high, 5 cm deep, just above the skirting) with double sockets, single sockets
  # and data outlets on it, where desks and printers are plugged in.
  - {kind: box, name: trunk_w, material: trunking, xyz: [0.025, 3.275, 0.17], size: [0.05, 5.25, 0.1]}
  - {kind: box, name: trunk_p, material: trunking, xyz: [9.875, 5.475, 0.17], size: [0.05, 1.55, 0.1]}
  - {kind: box, name: trunk_n, material: trunking, xyz: [5.35, 9.475, 0.17], size: [0.6, 0.05, 0.1]}
  - {kind: box, name: trunk_se, material: trunking, xyz: [10.575, 0.025, 0.17], size: [0.75, 0.05, 0.1]}
  - {kind: box, name: trunk_e1, material: trunking, xyz: [15.275, 1.525, 0.17], size: [0.05, 1.65, 0.1]}
  - {kind: box, name: trunk_e2, material: trunking, xyz: [15.275, 4.25, 0.17], size: [0.05, 1.2, 0.1]}
  - {kind: poster, name: outlet_1, material: plate_socket2, xyz: [0.05, 1, 0.1325], rpy_deg: [0, 0, 0], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_2, material: plate_data, xyz: [0.05, 2.2, 0.1325], rpy_deg: [0, 0, 0], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_3, material: plate_socket2, xyz: [0.05, 3, 0.1325], rpy_deg: [0, 0, 0], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_4, material: plate_socket1, xyz: [0.05, 3.8, 0.1325], rpy_deg: [0, 0, 0], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_5, material: plate_socket2, xyz: [0.05, 5.2, 0.1325], rpy_deg: [0, 0, 0], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_6, material: plate_data, xyz: [0.05, 5.7, 0.1325], rpy_deg: [0, 0, 0], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_7, material: plate_socket2, xyz: [9.85, 4.9, 0.1325], rpy_deg: [0, 0, 180], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_8, material: plate_data, xyz: [9.85, 5.3, 0.1325], rpy_deg: [0, 0, 180], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_9, material: plate_socket2, xyz: [9.85, 5.7, 0.1325], rpy_deg: [0, 0, 180], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_10, material: plate_data, xyz: [9.85, 6.1, 0.1325], rpy_deg: [0, 0, 180], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_11, material: plate_socket2, xyz: [5.35, 9.45, 0.1325], rpy_deg: [0, 0, -90], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_12, material: plate_socket2, xyz: [10.4, 0.05, 0.1325], rpy_deg: [0, 0, 90], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_13, material: plate_data, xyz: [10.8, 0.05, 0.1325], rpy_deg: [0, 0, 90], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_14, material: plate_socket2, xyz: [15.25, 1, 0.1325], rpy_deg: [0, 0, 180], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_15, material: plate_data, xyz: [15.25, 1.9, 0.1325], rpy_deg: [0, 0, 180], size: [0.086, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_16, material: plate_socket2, xyz: [15.25, 4, 0.1325], rpy_deg: [0, 0, 180], size: [0.146, 0.075], thickness_m: 0.012}
  - {kind: poster, name: outlet_17, material: plate_socket1, xyz: [15.25, 4.6, 0.1325], rpy_deg: [0, 0, 180], size: [0.086, 0.075], thickness_m: 0.012}
  # Light switches by the doorways, 1.05 m up.
  - {kind: poster, name: switch_pw_s, material: plate_switch2, xyz: [9.9, 3.35, 1.05], rpy_deg: [0, 0, 180], size: [0.086, 0.086], thickness_m: 0.012}
  - {kind: poster, name: switch_pw_n, material: plate_switch, xyz: [9.9, 6.15, 1.05], rpy_deg: [0, 0, 180], size: [0.086, 0.086], thickness_m: 0.012}
  - {kind: poster, name: switch_pe_s, material: plate_switch, xyz: [10.1, 3.35, 1.05], rpy_deg: [0, 0, 0], size: [0.086, 0.086], thickness_m: 0.012}
  - {kind: poster, name: switch_pe_n, material: plate_switch2, xyz: [10.1, 6.15, 1.05], rpy_deg: [0, 0, 0], size: [0.086, 0.086], thickness_m: 0.012}
  - {kind: poster, name: switch_door, material: plate_switch, xyz: [15.3, 7.8, 1.05], rpy_deg: [0, 0, 180], size: [0.086, 0.086], thickness_m: 0.012}
  # Notice boards with pinned sheets: over the partition radiator and on the north wall of the west room.
  - {kind: poster, name: notice_board_p, material: notice_1, xyz: [9.9, 4.8, 0.95], rpy_deg: [0, 0, 180], size: [1.2, 0.9], thickness_m: 0.02}
  - {kind: poster, name: notice_board_n, material: notice_2, xyz: [7.68, 9.5, 0.95], rpy_deg: [0, 0, -90], size: [0.6, 0.8], thickness_m: 0.02}
  # The east door's leaf (closed, set 4 cm into the frame), its lever handle with a lock plate, and a kick plate.
  - {kind: box, name: door_east_leaf, material: door_wood, xyz: [15.36, 8.5, 1.03], size: [0.04, 0.9, 2.04]}
  - {kind: box, name: door_east_handle, material: alu, xyz: [15.315, 8.17, 1], size: [0.03, 0.14, 0.025]}
  - {kind: box, name: door_east_lockplate, material: alu, xyz: [15.337, 8.12, 0.93], size: [0.006, 0.05, 0.2]}
  - {kind: box, name: door_east_kickplate, material: alu, xyz: [15.337, 8.5, 0.12], size: [0.006, 0.86, 0.2]}
  # Drawer fronts of the steel cabinets: four drawers each, the gaps between them, a handle and a label card
  # in its holder on every drawer.
  - {kind: box, name: cabinet_1_handle_0, material: alu, xyz: [3, 8.938, 0.19], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_1_label_0, material: label_2, xyz: [3, 8.95, 0.225], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_1_gap_1, material: plastic_dark, xyz: [3, 8.948, 0.3], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_1_handle_1, material: alu, xyz: [3, 8.938, 0.49], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_1_label_1, material: label_3, xyz: [3, 8.95, 0.525], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_1_gap_2, material: plastic_dark, xyz: [3, 8.948, 0.6], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_1_handle_2, material: alu, xyz: [3, 8.938, 0.79], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_1_label_2, material: label_1, xyz: [3, 8.95, 0.825], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_1_gap_3, material: plastic_dark, xyz: [3, 8.948, 0.9], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_1_handle_3, material: alu, xyz: [3, 8.938, 1.09], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_1_label_3, material: label_2, xyz: [3, 8.95, 1.125], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_2_handle_0, material: alu, xyz: [3.8, 8.938, 0.19], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_2_label_0, material: label_3, xyz: [3.8, 8.95, 0.225], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_2_gap_1, material: plastic_dark, xyz: [3.8, 8.948, 0.3], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_2_handle_1, material: alu, xyz: [3.8, 8.938, 0.49], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_2_label_1, material: label_1, xyz: [3.8, 8.95, 0.525], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_2_gap_2, material: plastic_dark, xyz: [3.8, 8.948, 0.6], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_2_handle_2, material: alu, xyz: [3.8, 8.938, 0.79], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_2_label_2, material: label_2, xyz: [3.8, 8.95, 0.825], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_2_gap_3, material: plastic_dark, xyz: [3.8, 8.948, 0.9], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_2_handle_3, material: alu, xyz: [3.8, 8.938, 1.09], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_2_label_3, material: label_3, xyz: [3.8, 8.95, 1.125], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_3_handle_0, material: alu, xyz: [4.6, 8.938, 0.19], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_3_label_0, material: label_1, xyz: [4.6, 8.95, 0.225], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_3_gap_1, material: plastic_dark, xyz: [4.6, 8.948, 0.3], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_3_handle_1, material: alu, xyz: [4.6, 8.938, 0.49], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_3_label_1, material: label_2, xyz: [4.6, 8.95, 0.525], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_3_gap_2, material: plastic_dark, xyz: [4.6, 8.948, 0.6], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_3_handle_2, material: alu, xyz: [4.6, 8.938, 0.79], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_3_label_2, material: label_3, xyz: [4.6, 8.95, 0.825], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_3_gap_3, material: plastic_dark, xyz: [4.6, 8.948, 0.9], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_3_handle_3, material: alu, xyz: [4.6, 8.938, 1.09], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_3_label_3, material: label_1, xyz: [4.6, 8.95, 1.125], rpy_deg: [0, 0, -90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_e_handle_0, material: alu, xyz: [13, 0.562, 0.19], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_e_label_0, material: label_3, xyz: [13, 0.55, 0.225], rpy_deg: [0, 0, 90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_e_gap_1, material: plastic_dark, xyz: [13, 0.552, 0.3], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_e_handle_1, material: alu, xyz: [13, 0.562, 0.49], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_e_label_1, material: label_1, xyz: [13, 0.55, 0.525], rpy_deg: [0, 0, 90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_e_gap_2, material: plastic_dark, xyz: [13, 0.552, 0.6], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_e_handle_2, material: alu, xyz: [13, 0.562, 0.79], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_e_label_2, material: label_2, xyz: [13, 0.55, 0.825], rpy_deg: [0, 0, 90], size: [0.1, 0.045], thickness_m: 0.004}
  - {kind: box, name: cabinet_e_gap_3, material: plastic_dark, xyz: [13, 0.552, 0.9], size: [0.76, 0.006, 0.006]}
  - {kind: box, name: cabinet_e_handle_3, material: alu, xyz: [13, 0.562, 1.09], size: [0.18, 0.024, 0.022]}
  - {kind: poster, name: cabinet_e_label_3, material: label_3, xyz: [13, 0.55, 1.125], rpy_deg: [0, 0, 90], size: [0.1, 0.045], thickness_m: 0.004}
  # Clutter low on the walls (what the robot camera, 0.33 m up, sees from 1-2 m). North steel cabinets: a
  # printed sheet and a note held by magnets, stickers; a paper-recycling bin with its label beside them.
  - {kind: poster, name: cabinet_1_sheet, material: print_sheet_1, xyz: [3.215, 8.95, 0.33], rpy_deg: [0, 0, -90], size: [0.18, 0.25], thickness_m: 0.002}
  - {kind: poster, name: cabinet_1_note, material: print_sheet_2, xyz: [3.2, 8.95, 0.035], rpy_deg: [0, 0, -90], size: [0.15, 0.2], thickness_m: 0.002}
  - {kind: poster, name: cabinet_1_sticker_a, material: sticker_blue, xyz: [2.76, 8.95, 0.06], rpy_deg: [0, 0, -90], size: [0.1, 0.1], thickness_m: 0.002}
  - {kind: poster, name: cabinet_1_sticker_b, material: sticker_red, xyz: [3.25, 8.95, 0.68], rpy_deg: [0, 0, -90], size: [0.08, 0.06], thickness_m: 0.002}
  - {kind: poster, name: cabinet_3_sticker, material: sticker_green, xyz: [4.36, 8.95, 0.64], rpy_deg: [0, 0, -90], size: [0.07, 0.07], thickness_m: 0.002}
  - {kind: box, name: bin_paper, material: bin_blue, xyz: [2.32, 9.25, 0.325], size: [0.36, 0.36, 0.65]}
  - {kind: poster, name: bin_paper_label, material: sign_recycle, xyz: [2.32, 9.07, 0.32], rpy_deg: [0, 0, -90], size: [0.22, 0.22], thickness_m: 0.002}
  # The west room's fire point by the partition: a red board behind the two extinguishers (water and CO2).
  - {kind: poster, name: fire_point_board, material: sign_fire_point, xyz: [9.9, 0.42, 0.15], rpy_deg: [0, 0, 180], size: [0.62, 0.85], thickness_m: 0.015}
  - {kind: fire_extinguisher, name: extinguisher_w2, material: extinguisher_red, detail_material: plastic_dark, xy: [9.78, 0.56], rpy_deg: [0, 0, 180], height_m: 0.5, radius_m: 0.07}
  # A low shelf of binders on the partition's west face between the doorways (0.24 m deep: the x = 8.5 aisle).
  - {kind: shelf, name: shelf_p, material: desk_light, xy: [9.73, 5.2], rpy_deg: [0, 0, 180], size: [0.24, 0.9, 0.8], boards: 3,
     book_materials: [binders_2, books_2, binders_1], book_fill: 0.8}
  # Archive boxes under the west whiteboard, labelled on their ends.
  - {kind: box, name: archive_box_1, material: archive_cardboard, xyz: [0.25, 1.55, 0.14], size: [0.38, 0.27, 0.28]}
  - {kind: box, name: archive_box_2, material: archive_cardboard, xyz: [0.26, 1.57, 0.42], rpy_deg: [0, 0, 4], size: [0.38, 0.27, 0.28]}
  - {kind: box, name: archive_box_3, material: archive_cardboard, xyz: [0.25, 1.88, 0.14], size: [0.38, 0.27, 0.28]}
  - {kind: poster, name: archive_box_1_label, material: box_label, xyz: [0.44, 1.55, 0.09], size: [0.16, 0.1], thickness_m: 0.002}
  - {kind: poster, name: archive_box_3_label, material: box_label_2, xyz: [0.44, 1.88, 0.09], size: [0.16, 0.1], thickness_m: 0.002}

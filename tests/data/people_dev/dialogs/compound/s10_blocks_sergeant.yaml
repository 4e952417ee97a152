version: 1
description: drill sergeant voice (caps), two rows of blocks (user at the robot's right); ordered stacking, end of the back row onto the tower, count, the rest next to, put back
scene: {file: scenes/s10_blocks_right.json}
grounder: auto
policy: pomdp
turns:
  - user: RECRUIT! FRONT ROW GREEN BLOCK ON TOP OF THE BIG BLUE BLOCK. THEN THE OTHER GREEN ONE ON TOP OF THAT. MOVE IT!
    expect: {places: [{object: 1, onto: 8}, {object: 7, onto: 1}], after: {rests_on: [[1, 8], [7, 1]], unmoved: [2, 3, 4, 5, 6, 8, 9], held: null}}
  - user: NOW THE RED BLOCK AT THE RIGHT END OF THE BACK ROW. ON THE TOWER. GO!
    expect: {places: {object: 6, onto: 7}, after: {rests_on: [[6, 7], [7, 1], [1, 8]], unmoved: [2, 4], held: null}}
  - user: HOW MANY BLOCKS IN THAT TOWER, SOLDIER?
    expect: {asks: false, says: "4"}
  - user: THE REST OF THE RED BLOCKS, BOTH OF 'EM, RIGHT NEXT TO THE YELLOW ONE. ONE EACH SIDE.
    expect: {after: {next_to: [[2, 3], [4, 3]], moved: [4], unmoved: [3, 5], rests_on: [[6, 7]], held: null}}
  - user: AS YOU WERE! PUT THE TOP BLOCK OF THE TOWER BACK WHERE IT CAME FROM.
    expect: {after: {unmoved: [6], on_table: [6], rests_on: [[7, 1], [1, 8]], held: null}}

version: 1
description: non-native speaker at the robot's left moving balls, duck, can and bottle around the kitchen table
scene: {file: scenes/kitchen_left.json}
grounder: auto
policy: pomdp
turns:
  - user: Please take the yellow ball and put it in the green bowl, after that put the duck next of the red mug.
    expect:
      after: {rests_on: [[5, 4]], next_to: [[9, 1]], moved: [5, 9], unmoved: [1, 4], held: null}
  - user: Sorry, my mistake. Put the duck back on his place, then give me the red can.
    expect:
      after: {unmoved: [9], in_front_of: [[7, 3], [7, 4]], moved: [7]}
  - user: Now the orange ball put in front of the blue mug, and the yellow ball take out from the bowl and put it behind of the red mug.
    expect:
      after: {in_front_of: [[6, 2]], behind: [[5, 1]], on_table: [5, 6], moved: [5, 6], unmoved: [1, 2], held: null}
  - user: Please the bottle put behind the blue mug, then the red can back where it was before.
    expect:
      after: {behind: [[8, 2]], unmoved: [7, 2], moved: [8], on_table: [7, 8], held: null}

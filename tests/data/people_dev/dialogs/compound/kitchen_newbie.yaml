version: 1
description: "first-time user on a crowded counter, polite two-step requests and a count"
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: Hi, could you please pick up the green mug and put it down next to the red mug?
    expect: {after: {next_to: [[10, 4]], moved: [10], unmoved: [4], held: null}}
  - user: Thank you. Now would you put the yellow ball into the blue bowl, and then the orange ball as well?
    expect: {after: {rests_on: [[6, 5], [7, 5]]}}
  - user: How many balls are in the bowl now?
    expect: {says: "2"}
  - user: Please put the orange ball back where it was.
    expect: {after: {unmoved: [7], rests_on: [[6, 5]]}}
  - user: Could you bring me the small teddy, please?
    expect: {after: {moved: [8], held: null, unmoved: [3]}}
  - user: Could you take the yellow ball out of the bowl, put it next to the orange ball, and then put the white mug where the green mug used to be?
    expect: {after: {next_to: [[6, 7]], on_table: [6], moved: [1], in_front_of: [[1, 2]], unmoved: [2]}}

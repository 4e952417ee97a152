version: 1
description: primary teacher playing with letter and number blocks (user in front)
scene: {file: scenes/s9_labels_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "Let's build a letter tower! Put B on top of A, then C on top of B."
    expect: {after: {rests_on: [[2, 1], [3, 2]], unmoved: [1]}}
  - user: "How many white blocks are there to the right of our tower?"
    expect: {says: "2"}
  - user: "Lovely. Now swap block 1 and block 2 around."
    expect: {after: {left_of: [[7, 6]], moved: [6, 7]}}
  - user: "Put E on D, and the dad mug right next to them."
    expect: {after: {rests_on: [[5, 4]], next_to: [[8, 4]]}}
  - user: "Oops, C should go back where it was."
    expect: {places: {object: 3, near: [0.56, 0.0]}, after: {rests_on: [[2, 1]]}}

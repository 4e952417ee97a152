version: 1
description: very polite voice, labelled mugs and cans (user in front); count left of, line up along the front in order, hand me, put it back, bowl then beside
scene: {file: scenes/s10_mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: Excuse me, could you tell me how many mugs are to the left of the coke can?
    expect: {asks: false, says: "2", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9]}}
  - user: Thank you. Would you kindly line the three mugs up along the front edge, keeping them in the order they're in now?
    expect: {after: {moved: [1, 2, 3], in_front_of: [[1, 4], [2, 4], [2, 5], [3, 5]], left_of: [[1, 2], [2, 3]], unmoved: [4, 5, 6, 9], held: null}}
  - user: Lovely. Would you please hand me the coke can?
    expect: {asks: false, after: {moved: [5], unmoved: [4]}}
  - user: Oh, I'm so sorry, I've changed my mind. Could you put it back where it was?
    expect: {after: {unmoved: [5], held: null}}
  - user: Please put the orange ball in the yellow bowl, and then set the pink teddy down beside the bowl. Thank you ever so much.
    expect: {after: {rests_on: [[7, 9]], next_to: [[8, 9]], moved: [7, 8], unmoved: [4, 5, 9], held: null}}

% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-0001  sha256: 71561509bf7de10524ee9f506251322962d8e685de9794d01c60c4079be6f394
% partition rank: 4  locations: 6  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
at(o_dish_4,l_l4).
at(o_dish_5,l_l5).
at(o_dish_6,l_l2).
leg(l_l1,l_l2,282).
leg(l_l1,l_l3,220).
leg(l_l1,l_l4,323).
leg(l_l1,l_l5,369).
leg(l_l2,l_l1,282).
leg(l_l2,l_l3,262).
leg(l_l2,l_l4,342).
leg(l_l2,l_l5,379).
leg(l_l3,l_l1,220).
leg(l_l3,l_l2,262).
leg(l_l3,l_l4,323).
leg(l_l3,l_l5,368).
leg(l_l4,l_l1,323).
leg(l_l4,l_l2,342).
leg(l_l4,l_l3,323).
leg(l_l4,l_l5,266).
leg(l_l5,l_l1,369).
leg(l_l5,l_l2,379).
leg(l_l5,l_l3,368).
leg(l_l5,l_l4,266).
leg(l_start,l_l1,289).
leg(l_start,l_l2,243).
leg(l_start,l_l3,269).
leg(l_start,l_l4,301).
leg(l_start,l_l5,336).

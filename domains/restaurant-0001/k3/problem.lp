% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-0001  sha256: 71561509bf7de10524ee9f506251322962d8e685de9794d01c60c4079be6f394
% partition rank: 3  locations: 5  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
at(o_dish_4,l_l4).
at(o_dish_5,l_l4).
at(o_dish_6,l_l2).
bound(1034).
end_regret(l_l1,12).
end_regret(l_l2,0).
end_regret(l_l3,23).
end_regret(l_l4,0).
end_regret(l_start,43).
leg(l_l1,l_l2,285).
leg(l_l1,l_l3,221).
leg(l_l1,l_l4,336).
leg(l_l2,l_l1,285).
leg(l_l2,l_l3,264).
leg(l_l2,l_l4,348).
leg(l_l3,l_l1,221).
leg(l_l3,l_l2,264).
leg(l_l3,l_l4,334).
leg(l_l4,l_l1,336).
leg(l_l4,l_l2,348).
leg(l_l4,l_l3,334).
leg(l_start,l_l1,288).
leg(l_start,l_l2,244).
leg(l_start,l_l3,267).
leg(l_start,l_l4,305).
regret(l_l1,l_l2,10).
regret(l_l1,l_l3,0).
regret(l_l1,l_l4,0).
regret(l_l2,l_l1,41).
regret(l_l2,l_l3,31).
regret(l_l2,l_l4,0).
regret(l_l3,l_l1,0).
regret(l_l3,l_l2,0).
regret(l_l3,l_l4,9).
regret(l_l4,l_l1,92).
regret(l_l4,l_l2,61).
regret(l_l4,l_l3,101).
regret(l_start,l_l1,87).
regret(l_start,l_l2,0).
regret(l_start,l_l3,77).
regret(l_start,l_l4,0).

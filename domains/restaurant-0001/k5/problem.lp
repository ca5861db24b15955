% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-0001  sha256: 71561509bf7de10524ee9f506251322962d8e685de9794d01c60c4079be6f394
% partition rank: 5  locations: 5  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l1).
at(o_dish_4,l_l3).
at(o_dish_5,l_l3).
at(o_dish_6,l_l4).
bound(1165).
end_regret(l_l1,13).
end_regret(l_l2,0).
end_regret(l_l3,0).
end_regret(l_l4,49).
end_regret(l_start,42).
leg(l_l1,l_l2,345).
leg(l_l1,l_l3,334).
leg(l_l1,l_l4,266).
leg(l_l2,l_l1,345).
leg(l_l2,l_l3,414).
leg(l_l2,l_l4,279).
leg(l_l3,l_l1,334).
leg(l_l3,l_l2,414).
leg(l_l3,l_l4,345).
leg(l_l4,l_l1,266).
leg(l_l4,l_l2,279).
leg(l_l4,l_l3,345).
leg(l_start,l_l1,273).
leg(l_start,l_l2,310).
leg(l_start,l_l3,305).
leg(l_start,l_l4,241).
regret(l_l1,l_l2,30).
regret(l_l1,l_l3,0).
regret(l_l1,l_l4,0).
regret(l_l2,l_l1,30).
regret(l_l2,l_l3,67).
regret(l_l2,l_l4,0).
regret(l_l3,l_l1,19).
regret(l_l3,l_l2,86).
regret(l_l3,l_l4,66).
regret(l_l4,l_l1,0).
regret(l_l4,l_l2,0).
regret(l_l4,l_l3,47).
regret(l_start,l_l1,0).
regret(l_start,l_l2,24).
regret(l_start,l_l3,0).
regret(l_start,l_l4,4).

% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o05-1  sha256: 5d57ab45ecc4dbefb2cfccf36558a04170ceade10fced57bccc40e3c64383f8b
% partition rank: 1  locations: 4  goal objects: 4
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
at(o_dish_4,l_l3).
bound(904).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,0).
end_regret(l_start,0).
leg(l_l1,l_l2,399).
leg(l_l1,l_l3,348).
leg(l_l2,l_l1,399).
leg(l_l2,l_l3,298).
leg(l_l3,l_l1,348).
leg(l_l3,l_l2,298).
leg(l_start,l_l1,308).
leg(l_start,l_l2,432).
leg(l_start,l_l3,406).
regret(l_l1,l_l2,101).
regret(l_l1,l_l3,50).
regret(l_l2,l_l1,91).
regret(l_l2,l_l3,0).
regret(l_l3,l_l1,40).
regret(l_l3,l_l2,0).
regret(l_start,l_l1,0).
regret(l_start,l_l2,134).
regret(l_start,l_l3,108).

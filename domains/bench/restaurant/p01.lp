% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o03-1  sha256: 38b7b6d22d187952f2569450634ad9a485e7fe2d924c81bcddc8ddecbc25431b
% partition rank: 1  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
bound(1036).
end_regret(l_l1,0).
end_regret(l_l2,67).
end_regret(l_l3,0).
end_regret(l_start,106).
leg(l_l1,l_l2,354).
leg(l_l1,l_l3,447).
leg(l_l2,l_l1,354).
leg(l_l2,l_l3,367).
leg(l_l3,l_l1,447).
leg(l_l3,l_l2,367).
leg(l_start,l_l1,368).
leg(l_start,l_l2,248).
leg(l_start,l_l3,328).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,13).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,0).
regret(l_l3,l_l1,26).
regret(l_l3,l_l2,13).
regret(l_start,l_l1,53).
regret(l_start,l_l2,0).
regret(l_start,l_l3,0).

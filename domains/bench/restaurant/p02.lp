% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o03-2  sha256: 92fc3aec2234044c1d9601514104c5d6f60ac061987a39c6f84d344ae066106a
% partition rank: 1  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
bound(934).
end_regret(l_l1,0).
end_regret(l_l2,0).
end_regret(l_l3,0).
end_regret(l_start,3).
leg(l_l1,l_l2,376).
leg(l_l1,l_l3,387).
leg(l_l2,l_l1,376).
leg(l_l2,l_l3,290).
leg(l_l3,l_l1,387).
leg(l_l3,l_l2,290).
leg(l_start,l_l1,454).
leg(l_start,l_l2,287).
leg(l_start,l_l3,268).
regret(l_l1,l_l2,86).
regret(l_l1,l_l3,116).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,19).
regret(l_l3,l_l1,11).
regret(l_l3,l_l2,0).
regret(l_start,l_l1,81).
regret(l_start,l_l2,0).
regret(l_start,l_l3,0).

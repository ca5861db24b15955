% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o05-2  sha256: 080efa22f51d84dc0de7e2453b0e0fe517a8298a2f3b00d1ffb4af94a10db56f
% partition rank: 1  locations: 5  goal objects: 4
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_3,l_l2).
at(o_dish_4,l_l3).
at(o_dish_5,l_l4).
bound(1096).
end_regret(l_l1,0).
end_regret(l_l2,2).
end_regret(l_l3,2).
end_regret(l_l4,0).
end_regret(l_start,0).
leg(l_l1,l_l2,274).
leg(l_l1,l_l3,307).
leg(l_l1,l_l4,359).
leg(l_l2,l_l1,274).
leg(l_l2,l_l3,272).
leg(l_l2,l_l4,339).
leg(l_l3,l_l1,307).
leg(l_l3,l_l2,272).
leg(l_l3,l_l4,274).
leg(l_l4,l_l1,359).
leg(l_l4,l_l2,339).
leg(l_l4,l_l3,274).
leg(l_start,l_l1,360).
leg(l_start,l_l2,296).
leg(l_start,l_l3,301).
leg(l_start,l_l4,337).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,33).
regret(l_l1,l_l4,83).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,0).
regret(l_l2,l_l4,65).
regret(l_l3,l_l1,33).
regret(l_l3,l_l2,0).
regret(l_l3,l_l4,0).
regret(l_l4,l_l1,83).
regret(l_l4,l_l2,65).
regret(l_l4,l_l3,0).
regret(l_start,l_l1,84).
regret(l_start,l_l2,22).
regret(l_start,l_l3,27).
regret(l_start,l_l4,61).

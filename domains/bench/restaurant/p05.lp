% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o05-2  sha256: 080efa22f51d84dc0de7e2453b0e0fe517a8298a2f3b00d1ffb4af94a10db56f
% partition rank: 1  locations: 6  goal objects: 5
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
bound(1286).
end_regret(l_l1,32).
end_regret(l_l2,13).
end_regret(l_l3,26).
end_regret(l_l4,60).
end_regret(l_l5,0).
end_regret(l_start,0).
leg(l_l1,l_l2,228).
leg(l_l1,l_l3,276).
leg(l_l1,l_l4,323).
leg(l_l1,l_l5,375).
leg(l_l2,l_l1,228).
leg(l_l2,l_l3,295).
leg(l_l2,l_l4,299).
leg(l_l2,l_l5,368).
leg(l_l3,l_l1,276).
leg(l_l3,l_l2,295).
leg(l_l3,l_l4,248).
leg(l_l3,l_l5,308).
leg(l_l4,l_l1,323).
leg(l_l4,l_l2,299).
leg(l_l4,l_l3,248).
leg(l_l4,l_l5,274).
leg(l_l5,l_l1,375).
leg(l_l5,l_l2,368).
leg(l_l5,l_l3,308).
leg(l_l5,l_l4,274).
leg(l_start,l_l1,353).
leg(l_start,l_l2,325).
leg(l_start,l_l3,335).
leg(l_start,l_l4,302).
leg(l_start,l_l5,337).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,0).
regret(l_l1,l_l4,81).
regret(l_l1,l_l5,73).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,0).
regret(l_l2,l_l4,38).
regret(l_l2,l_l5,47).
regret(l_l3,l_l1,61).
regret(l_l3,l_l2,61).
regret(l_l3,l_l4,0).
regret(l_l3,l_l5,0).
regret(l_l4,l_l1,142).
regret(l_l4,l_l2,99).
regret(l_l4,l_l3,0).
regret(l_l4,l_l5,0).
regret(l_l5,l_l1,134).
regret(l_l5,l_l2,108).
regret(l_l5,l_l3,0).
regret(l_l5,l_l4,0).
regret(l_start,l_l1,112).
regret(l_start,l_l2,65).
regret(l_start,l_l3,27).
regret(l_start,l_l4,28).
regret(l_start,l_l5,3).

% s3o bench generate: family restaurant, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-o03-3  sha256: a315261206d889d1ca7f11885352d0f10a210e3a4c250ccb4c2fd17b71cd85ae
% partition rank: 1  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_dish_1,l_l1).
at(o_dish_2,l_l2).
at(o_dish_3,l_l3).
bound(843).
end_regret(l_l1,0).
end_regret(l_l2,19).
end_regret(l_l3,28).
end_regret(l_start,0).
leg(l_l1,l_l2,328).
leg(l_l1,l_l3,319).
leg(l_l2,l_l1,328).
leg(l_l2,l_l3,248).
leg(l_l3,l_l1,319).
leg(l_l3,l_l2,248).
leg(l_start,l_l1,404).
leg(l_start,l_l2,276).
leg(l_start,l_l3,307).
regret(l_l1,l_l2,52).
regret(l_l1,l_l3,52).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,0).
regret(l_l3,l_l1,0).
regret(l_l3,l_l2,0).
regret(l_start,l_l1,57).
regret(l_start,l_l2,0).
regret(l_start,l_l3,40).

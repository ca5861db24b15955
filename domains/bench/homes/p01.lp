% s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: home-o03-1  sha256: aabdb138956766358f263129851ccc25bbd1e6bf0dbca08b12cc72e0cae67363
% partition rank: 1  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_item_1,l_l1).
at(o_item_2,l_l2).
at(o_item_3,l_l3).
bound(766).
end_regret(l_l1,12).
end_regret(l_l2,0).
end_regret(l_l3,10).
end_regret(l_start,0).
leg(l_l1,l_l2,326).
leg(l_l1,l_l3,214).
leg(l_l2,l_l1,326).
leg(l_l2,l_l3,328).
leg(l_l3,l_l1,214).
leg(l_l3,l_l2,328).
leg(l_start,l_l1,237).
leg(l_start,l_l2,338).
leg(l_start,l_l3,231).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,0).
regret(l_l2,l_l1,102).
regret(l_l2,l_l3,102).
regret(l_l3,l_l1,0).
regret(l_l3,l_l2,0).
regret(l_start,l_l1,13).
regret(l_start,l_l2,0).
regret(l_start,l_l3,5).

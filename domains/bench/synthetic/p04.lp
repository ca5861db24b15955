% s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: synthetic-n05-1  sha256: 0000000000000000000000000000000000000000000000000000000000000000
% partition rank: 1  locations: 5  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: delta=5.0, gamma=20.0, seed=505, speed=0.4
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_obj01,l_loc01).
at(o_obj02,l_loc02).
at(o_obj03,l_loc03).
at(o_obj04,l_loc04).
at(o_obj05,l_loc01).
at(o_obj06,l_loc04).
bound(1193).
end_regret(l_loc01,0).
end_regret(l_loc02,0).
end_regret(l_loc03,0).
end_regret(l_loc04,0).
end_regret(l_start,0).
leg(l_loc01,l_loc02,426).
leg(l_loc01,l_loc03,369).
leg(l_loc01,l_loc04,413).
leg(l_loc02,l_loc01,426).
leg(l_loc02,l_loc03,381).
leg(l_loc02,l_loc04,242).
leg(l_loc03,l_loc01,369).
leg(l_loc03,l_loc02,381).
leg(l_loc03,l_loc04,402).
leg(l_loc04,l_loc01,413).
leg(l_loc04,l_loc02,242).
leg(l_loc04,l_loc03,402).
leg(l_start,l_loc01,421).
leg(l_start,l_loc02,251).
leg(l_start,l_loc03,415).
leg(l_start,l_loc04,213).
regret(l_loc01,l_loc02,184).
regret(l_loc01,l_loc03,0).
regret(l_loc01,l_loc04,200).
regret(l_loc02,l_loc01,57).
regret(l_loc02,l_loc03,12).
regret(l_loc02,l_loc04,29).
regret(l_loc03,l_loc01,0).
regret(l_loc03,l_loc02,139).
regret(l_loc03,l_loc04,189).
regret(l_loc04,l_loc01,44).
regret(l_loc04,l_loc02,0).
regret(l_loc04,l_loc03,33).
regret(l_start,l_loc01,52).
regret(l_start,l_loc02,9).
regret(l_start,l_loc03,46).
regret(l_start,l_loc04,0).

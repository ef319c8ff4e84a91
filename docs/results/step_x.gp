set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/step_x.png'
set title 'Step of the x setpoint in ISOLATE (time from the step)'
set xlabel 'time (s)'
set ylabel 'x (um)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
plot 'docs/results/step_x.dat' index 0 using 1:2 with lines lw 1.5 title 'x'

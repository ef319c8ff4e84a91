set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/contour_error.png'
set title 'Tracking error (platform time)'
set xlabel 'time (s)'
set ylabel 'error (um)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
plot 'docs/results/contour_error.dat' index 0 using 1:2 with lines lw 1.5 title 'x', \
     'docs/results/contour_error.dat' index 1 using 1:2 with lines lw 1.5 title 'y'

<Map>
  <Line x1="4" y1="8" x2="6" y2="8"/>
  <!-- the rest is commented out <Line x1="4" y1="7" x2="6" y2="7"/>
</Map>

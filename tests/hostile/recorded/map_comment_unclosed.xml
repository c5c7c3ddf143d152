<Map>
  <Line x1="1" y1="1" x2="5" y2="1"/>
  <!-- the rest is commented out <Line x1="2" y1="2" x2="6" y2="2"/>
</Map>

<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="FrenetCurve" class="vtkFrenetCurve" label="Frenet Curve">
      <Documentation
        long_help="A curve of frenetkit's catalog as a polyline with its Frenet frames, curvature and torsion, and their error bars."
        short_help="A catalog curve with its Frenet frames and error bars.">
        The curve is sampled at Samples points of its Range and differentiated by
        the library's verified step search (as frenetkit analyze does). The arrays
        are those of the Frenet Frames filter.
      </Documentation>
      <StringVectorProperty name="Curve" command="SetCurve" number_of_elements="1" default_values="helix">
        <StringListDomain name="list">
          <String value="helix"/>
          <String value="twisted_cubic"/>
          <String value="viviani"/>
          <String value="line"/>
          <String value="coaster"/>
        </StringListDomain>
        <Documentation>The catalog curve (its parameters keep their defaults).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Samples" command="SetSamples" number_of_elements="1" default_values="1000">
        <IntRangeDomain name="range" min="2"/>
        <Documentation>The number of samples, equally spaced in the parameter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Range" command="SetRange" number_of_elements="2" default_values="0 0">
        <Documentation>The parameter range t0 t1; 0 0 takes the curve's own.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder" number_of_elements="1" default_values="8">
        <EnumerationDomain name="enum">
          <Entry value="2" text="2"/>
          <Entry value="4" text="4"/>
          <Entry value="6" text="6"/>
          <Entry value="8" text="8"/>
        </EnumerationDomain>
        <Documentation>The order of the finite differences.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="FrenetFrames" class="vtkFrenetFrames" label="Frenet Frames">
      <Documentation
        long_help="The Frenet frame T, N, B, the curvature and the torsion of every polyline, with their error bars (frenetkit)."
        short_help="Frenet frames, curvature and torsion of polylines, with error bars.">
        Each polyline is one curve, sampled on its chord length and differentiated
        by least-squares fits whose window and order each sample chooses from the
        data. Adds the point arrays T, N (the active normals), B, curvature, torsion,
        curvature_error, torsion_error, tangent_error, frame_error, speed, arclength,
        quaternion (scalar first, sign-continuous), rotation_vector, darboux and degenerate (1 where the curvature is zero within its bar: no frame).
        Every value is within its _error of the truth; a point on no polyline is NaN.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Polylines: each line cell is one curve.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Order" command="SetOrder" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="auto"/>
          <Entry value="2" text="2"/>
          <Entry value="4" text="4"/>
          <Entry value="6" text="6"/>
          <Entry value="8" text="8"/>
        </EnumerationDomain>
        <Documentation>The order of the fits (the truncation order of the third derivative); auto: each sample takes the one with the smallest bar (high on clean data, low on noisy).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Smoothing" command="SetSmoothing" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="-1" max="1000000"/>
        <Documentation>The half window of the fits in samples: 0 chooses it per sample from the data (auto), -1 uses the fewest samples the order needs (clean data), k uses k samples each side.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
